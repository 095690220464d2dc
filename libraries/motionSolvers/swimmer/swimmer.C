/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimmer.H"
#include "monitorPointCheck.H"
#include "amplitudeCheck.H"
#include "profiling.H"
#include "syncTools.H"
#include "Time.H"
#include "volFields.H"
#include "planarMotionCheck.H"
#include "wallPolyPatch.H"
#include "caseKinematicsReader.H"
#include "deformationExtent.H"
#include "timeStepCheck.H"
#include "kinematicsInput.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList Foam::swimmer::zoneCells(const checkedDict& dict) const
{
    const word zoneName(dict.get<word>("cellZone"));
    const label zonei = mesh_.cellZones().findZoneID(zoneName);
    if (zonei < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'cellZone' in dictionary " << dict.name()
            << ": no cellZone '" << zoneName << "' in the mesh."
            << " Valid cellZones: " << mesh_.cellZones().names()
            << exit(FatalIOError);
    }
    return mesh_.cellZones()[zonei];
}


void Foam::swimmer::checkBodyPatches(const checkedDict& dict) const
{
    // The force is that of the moved body: a patch that is no wall, or a
    // wall outside the moved zone (the background's, another swimmer's),
    // would falsify it
    bitSet inZone(mesh_.nCells());
    inZone.set(cells_);

    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    wordList bad;
    for (const label patchi : bodyPatches_)
    {
        const polyPatch& pp = patches[patchi];
        label nOutside = 0;
        for (const label celli : pp.faceCells())
        {
            if (!inZone.test(celli))
            {
                ++nOutside;
            }
        }
        const bool isWall = isA<wallPolyPatch>(pp);
        if
        (
            !isWall
         || returnReduce(nOutside, sumOp<label>()) > 0
         || returnReduce(pp.size(), sumOp<label>()) == 0
        )
        {
            bad.append(pp.name() + (isWall ? "" : " (type " + pp.type() + ")"));
        }
    }
    if (bad.size())
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'bodyPatches' in dictionary " << dict.name()
            << ": " << bad << " are not wall patches (with faces) of the"
            << " moved cellZone '" << dict.get<word>("cellZone") << "'."
            << " Give only the swimmer's walls inside that zone"
            << exit(FatalIOError);
    }
}


void Foam::swimmer::checkTimeStep
(
    const checkedDict& dict,
    const checkedDict& coeffs
) const
{
    // The beat needs resolving when the body deforms (a body of zero
    // amplitude has no beat period), and the body's motion must be of a
    // plausible size against its length
    const scalar T = kinematics_->period();
    if (amplitudeCheck::maxDisplacement(*kinematics_, zonePoints0_) > 0)
    {
        timeStepCheck::check(mesh_.time(), T, coeffs);

        // The body's own points: the size of its motion against its length
        labelHashSet bodyPoints;
        for (const label patchi : bodyPatches_)
        {
            bodyPoints.insert(mesh_.boundaryMesh()[patchi].meshPoints());
        }
        amplitudeCheck::check
        (
            amplitudeCheck::maxDisplacement
            (
                *kinematics_, pointField(points0_, bodyPoints.sortedToc())
            ),
            *kinematics_,
            dict.subDict("kinematics").dict()
        );
    }
    else
    {
        // read, so that it is not an unknown keyword
        coeffs.found("minStepsPerPeriod");
    }
}


Foam::word Foam::swimmer::context(const word& caller) const
{
    return name_.empty() ? caller : word(caller + ':' + name_);
}


Foam::swimObservation Foam::swimmer::observation
(
    const scalar t,
    const HashTable<point>& school
) const
{
    // Yaw: the rotation of the longitudinal axis about the vertical one
    const vector l = kinematics_->frame().longitudinal();
    const vector up = kinematics_->frame().vertical();
    const vector rl = body_->rotation() & l;

    swimObservation obs;
    obs.time = t;
    obs.swimmer = name_;
    obs.direction = body_->direction();
    obs.school = school;
    obs.position = body_->translation();
    obs.distance = body_->position();
    obs.speed = body_->speed();
    obs.yaw = atan2(rl & (up ^ l), rl & l);
    obs.yawRate = body_->angularVelocity() & up;
    obs.force = forces_ ? forces_->total() : Zero;
    obs.moment = forces_ ? forces_->moment() : Zero;
    obs.gait = kinematics_->gait().values(t);

    obs.inputPower = std::nan("");
    addProfiling(flow, "swimmerMotion::flowObservation");
    if (deformationVelocity_ && forces_)
    {
        forces_->faceForces(bodyPatches_, facePressure_, faceViscous_);
        deformationVelocity_->evaluate(t);
        obs.inputPower = returnReduce
        (
            deformationVelocity_->inputPower(facePressure_, faceViscous_),
            sumOp<scalar>()
        );
    }
    if (sensors_ && forces_)
    {
        obs.sensors = sensors_->sample(*body_);
    }
    return obs;
}


void Foam::swimmer::makeFlowObservation(const checkedDict& dict)
{
    deformationVelocity_.reset
    (
        new deformationVelocity
        (
            mesh_, points0_, bodyPatches_, *kinematics_, *body_
        )
    );

    const checkedDict controller(dict.subDict("controller"));
    const dictionary* sensorsDict = controller.findDict("sensors");
    if (sensorsDict)
    {
        sensors_.reset
        (
            new bodySensors
            (
                refCast<const fvMesh>(mesh_), checkedDict(*sensorsDict),
                cells_, rhoInf_, forcesDict_.get<word>("p"),
                forcesDict_.get<word>("U")
            )
        );
        Info<< "swimmerMotion: " << sensors_->size() << " sensors for the"
            << " controller" << endl;
    }
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::labelList Foam::swimmer::cellPoints
(
    const polyMesh& mesh,
    const labelUList& cells
)
{
    bitSet isCellPoint(mesh.nPoints());
    for (const label celli : cells)
    {
        isCellPoint.set(mesh.cellPoints()[celli]);
    }
    boolList isMoved(isCellPoint.values());
    syncTools::syncPointList(mesh, isMoved, orEqOp<bool>(), false);
    return findIndices(isMoved, true);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimmer::swimmer
(
    const word& name,
    const checkedDict& dict,
    const checkedDict& coeffs,
    const polyMesh& mesh,
    const pointField& points0,
    const vector& planeNormal
)
:
    mesh_(mesh),
    name_(name),
    coeffsName_(coeffs.name()),
    points0_(points0),
    planeNormal_(planeNormal),
    cells_(),
    zonePoints_(),
    zonePoints0_(),
    bodyPatches_(caseKinematicsReader::bodyPatches(dict, mesh.boundaryMesh())),
    kinematics_(swimmerKinematics::New(dict.subDict("kinematics"))),
    weights_(),
    body_
    (
        bodyMotion::New
        (
            dict, -kinematics_->frame().longitudinal(), mesh.time()
        )
    ),
    rhoInf_
    (
        body_->hasState()
      ? kinematicsInput::read(coeffs, "rhoInf", kinematicsInput::positive())
      : kinematicsInput::readOrDefault
        (
            coeffs, "rhoInf", 1, kinematicsInput::positive()
        )
    ),
    divergenceCheck_(coeffs),
    forces_(),
    lastRowTimeIndex_(-1),
    history_
    (
        mesh,
        coeffs,
        name.empty()
      ? fileName("swimmerMotion")
      : fileName("swimmerMotion"/name)
    ),
    state_(),
    inversionCheck_(),
    containmentCheck_(),
    control_()
{
    cells_ = zoneCells(dict);
    zonePoints_ = cellPoints(mesh, cells_);
    zonePoints0_ = pointField(points0_, zonePoints_);
    checkBodyPatches(dict);

    if (mag(planeNormal) > 0)
    {
        const planarMotionCheck planar(planeNormal);
        planar.checkKinematics
        (
            *kinematics_, zonePoints0_, mesh.time().startTime().value()
        );
        planar.checkDirection(body_->direction(), dict);
    }

    const deformationExtent extent(dict);
    weights_ = extent.weights(mesh, points0_, bodyPatches_, zonePoints_);

    // The restart record: the body's state and what it is computed with
    state_.reset
    (
        new swimmerBodyState
        (
            mesh,
            *body_,
            swimmerBodyState::identity
            (
                body_->type(), dict.subDict("kinematics").dict()
            ),
            coeffs.getOrDefault<bool>("allowChange", false),
            name.empty()
          ? swimmerBodyState::stateName
          : word(swimmerBodyState::stateName + '_' + name)
        )
    );

    // The monitor points lie on the body
    monitorPointCheck::check
    (
        mesh, bodyPatches_, points0_, *kinematics_,
        dict.subDict("kinematics").dict()
    );

    // The patches are the swimmer's, the field names and density shared
    forcesDict_ = swimForces::forcesDict(dict, coeffs, rhoInf_);

    checkTimeStep(dict, coeffs);

    if (coeffs.getOrDefault<bool>("checkCells", true))
    {
        // Every cell with a moved point can invert, also outside the zone
        bitSet isChecked(mesh.nCells());
        for (const label pointi : zonePoints_)
        {
            isChecked.set(mesh.pointCells()[pointi]);
        }
        inversionCheck_.reset
        (
            new cellInversionCheck(mesh, isChecked.sortedToc())
        );
        containmentCheck_ = oversetContainmentCheck::New(mesh, cells_);
        if (containmentCheck_)
        {
            Info<< "swimmerMotion: the moved block ";
            if (name.size())
            {
                Info<< name << ' ';
            }
            Info<< "must stay inside the background's bounding box "
                << containmentCheck_->background() << endl;
        }
    }

    if (dict.found("controller"))
    {
        control_.reset
        (
            new swimControlLoop(mesh, dict, kinematics_->gait(), name)
        );
        if (control_->controller().observesFlow())
        {
            makeFlowObservation(dict);
        }
    }

    Info<< "swimmerMotion: ";
    if (name.size())
    {
        Info<< name << ' ';
    }
    Info<< "moving " << returnReduce(zonePoints_.size(), sumOp<label>())
        << " points of " << returnReduce(cells_.size(), sumOp<label>())
        << " cells with " << kinematics_->type() << " kinematics, f = "
        << kinematics_->frequency() << " Hz, body " << body_->type() << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::swimmer::checkDensity
(
    const dictionary& dict,
    const scalar rhoInf
) const
{
    if (mag(rhoInf - rhoInf_) > 1e-12*max(rhoInf, rhoInf_))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'rhoInf' in dictionary " << dict.name() << " is "
            << rhoInf << " kg/m^3, the motion solver's (" << coeffsName_
            << ", default 1) " << rhoInf_ << " kg/m^3: the forces would"
            << " differ by a factor " << rhoInf/rhoInf_ << ". Give both the"
            << " same rhoInf (1 for kinematic pressure, the fluid's density"
            << " for p in Pa)." << exit(FatalIOError);
    }
}


void Foam::swimmer::checkOwnPatches
(
    const dictionary& dict,
    const word& key,
    const labelUList& patches
) const
{
    if (name_.empty())
    {
        return;
    }
    wordList foreign;
    for (const label patchi : patches)
    {
        if (!bodyPatches_.found(patchi))
        {
            foreign.append(mesh_.boundaryMesh()[patchi].name());
        }
    }
    if (foreign.size())
    {
        wordList own(bodyPatches_.size());
        forAll(bodyPatches_, i)
        {
            own[i] = mesh_.boundaryMesh()[bodyPatches_[i]].name();
        }
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in dictionary " << dict.name()
            << ": " << foreign << " are not body patches of swimmer '"
            << name_ << "' (its bodyPatches " << own << "). Give the"
            << " patches of the swimmer named by 'swimmer'"
            << exit(FatalIOError);
    }
}


bool Foam::swimmer::updateForces() const
{
    addProfiling(forces, "swimmerMotion::forces");
    const fvMesh& fvm = refCast<const fvMesh>(mesh_);
    const word pName(forcesDict_.get<word>("p"));
    if (!fvm.foundObject<volScalarField>(pName))
    {
        return false;
    }
    if (!forces_)
    {
        forces_.reset(new swimForces(fvm, forcesDict_));
    }
    forces_->update();
    return true;
}


Foam::scalar Foam::swimmer::fluidForce() const
{
    return forces_ ? (forces_->total() & body_->direction()) : 0;
}


void Foam::swimmer::writeBodyRow(const scalar t, const label timeIndex) const
{
    lastRowTimeIndex_ = timeIndex;
    if (forces_)
    {
        history_.write(t, *body_, *forces_);
    }
}


Foam::point Foam::swimmer::location() const
{
    pointField x(1, kinematics_->frame().origin());
    body_->place(x);
    return x[0];
}


void Foam::swimmer::update
(
    const scalar t,
    const scalar deltaT,
    const bool newStep,
    const word& caller,
    const HashTable<point>& school
)
{
    // A controller decides from the end of the last step
    if (control_ && newStep)
    {
        control_->update(observation(t - deltaT, school));
    }

    addProfiling(body, "swimmerMotion::body");
    const vector F(forces_ ? forces_->total() : Zero);
    const vector M(forces_ ? forces_->moment() : Zero);
    body_->update(t, deltaT, F, M, newStep);
    divergenceCheck_.check(*body_, F, M, t, context(caller));
}


void Foam::swimmer::place(const scalar t, pointField& points) const
{
    const pointField& X = zonePoints0_;

    vectorField d(X.size());
    vectorField v(X.size());
    kinematics_->evaluate(X, t, d, v);
    if (weights_.size())
    {
        d *= weights_;
    }

    // The deformed body at its initial placement, carried rigidly to the
    // body's current placement (in place: d becomes the new positions)
    pointField& x = d;
    x += X;
    body_->place(x);

    forAll(zonePoints_, i)
    {
        // 2D meshes stay planar: no motion normal to their plane
        const vector dx = x[i] - X[i];
        points[zonePoints_[i]] =
            X[i] + dx - (dx & planeNormal_)*planeNormal_;
    }
}


void Foam::swimmer::check(const pointField& points, const word& caller) const
{
    if (inversionCheck_)
    {
        inversionCheck_->check(points, context(caller));
    }
    if (containmentCheck_)
    {
        containmentCheck_->check(points, context(caller));
    }
}


// ************************************************************************* //
