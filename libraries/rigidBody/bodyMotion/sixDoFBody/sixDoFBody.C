/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "sixDoFBody.H"
#include "addToRunTimeSelectionTable.H"
#include "kinematicsInput.H"
#include "Time.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyMotions
{
    defineTypeNameAndDebug(sixDoFBody, 0);
    addToRunTimeSelectionTable(bodyMotion, sixDoFBody, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::bodyMotions::sixDoFBody::checked
(
    const checkedDict& dict
)
{
    kinematicsInput::read(dict, "mass", kinematicsInput::positive());
    dict.get<point>("centreOfMass");

    const diagTensor inertia(dict.get<diagTensor>("momentOfInertia"));
    if (cmptMin(inertia) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'momentOfInertia' in dictionary " << dict.name()
            << " is " << inertia << "; the principal moments must each be in"
            << " (0, inf) [kg m^2]" << exit(FatalIOError);
    }
    if (!dict.isDict("solver"))
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs the sub-dictionary"
            << " 'solver' { type Newmark | symplectic | CrankNicolson; }"
            << exit(FatalIOError);
    }
    kinematicsInput::readOrDefault
    (
        dict, "accelerationRelaxation", 1, kinematicsInput::range{0, 1, true, false}
    );
    return dict;
}


void Foam::bodyMotions::sixDoFBody::primeRelaxation() const
{
    // A separate body: a copy's solver would still move the original
    sixDoFRigidBodyMotion scratch(dict_, dict_, runTime_);
    scratch.update(true, Zero, Zero, 1, 1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyMotions::sixDoFBody::sixDoFBody
(
    const checkedDict& dict,
    const vector& direction,
    const Time& runTime
)
:
    bodyMotion(dict, direction),
    dict_(checked(dict)),
    runTime_(runTime),
    motion_(new sixDoFRigidBodyMotion(dict_, dict_, runTime)),
    initialOrientation_
    (
        dict.getOrDefault<tensor>
        (
            "initialOrientation",
            dict.getOrDefault<tensor>("orientation", tensor::I)
        )
    ),
    tolerance_
    (
        kinematicsInput::read
        (
            dict.subDict("coupling"), "tolerance", kinematicsInput::positive()
        )
    ),
    maxIterations_
    (
        kinematicsInput::readCount(dict.subDict("coupling"), "maxIterations", 1)
    ),
    iterations_(0),
    residual_(0)
{
    // What v1912's sixDoFRigidBodyMotion reads from the body dictionary
    // besides the entries checked above; its solver, restraints and
    // constraints are read whole by it
    dict.accept
    ({
        "centreOfRotation", "orientation", "velocity", "acceleration",
        "angularMomentum", "torque", "accelerationDamping", "report"
    });
    for (const word sub : {"solver", "restraints", "constraints"})
    {
        if (dict.isDict(sub))
        {
            dict.handOver(sub);
        }
    }

    primeRelaxation();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bodyMotions::sixDoFBody::position() const
{
    return
        (motion_->centreOfMass() - motion_->initialCentreOfMass())
      & direction();
}


Foam::scalar Foam::bodyMotions::sixDoFBody::speed() const
{
    return motion_->velocity(motion_->centreOfMass()) & direction();
}


Foam::scalar Foam::bodyMotions::sixDoFBody::acceleration() const
{
    return motion_->state().a() & direction();
}


Foam::vector Foam::bodyMotions::sixDoFBody::translation() const
{
    return motion_->centreOfMass() - motion_->initialCentreOfMass();
}


Foam::tensor Foam::bodyMotions::sixDoFBody::rotation() const
{
    return motion_->orientation() & initialOrientation_.T();
}


Foam::vector Foam::bodyMotions::sixDoFBody::angularVelocity() const
{
    return motion_->omega();
}


void Foam::bodyMotions::sixDoFBody::place(pointField& points) const
{
    points = motion_->transform(points);
}


void Foam::bodyMotions::sixDoFBody::update
(
    const scalar,
    const scalar dt,
    const vector& force,
    const vector& moment,
    const bool newStep
)
{
    if (newStep)
    {
        motion_->newTime();
        iterations_ = 0;
    }
    else if (iterations_ >= maxIterations_)
    {
        // Past maxIterations the body keeps its last solve (not converged)
        return;
    }
    else
    {
        ++iterations_;
    }

    // OpenFOAM's motion takes the moment about its centre of rotation
    const vector torque = moment - (motion_->centreOfRotation() ^ force);
    const vector aBefore = motion_->state().a();
    motion_->update(newStep, force, torque, dt, runTime_.deltaT0Value());
    residual_ = mag(motion_->state().a() - aBefore);
}


void Foam::bodyMotions::sixDoFBody::writeState(Ostream& os) const
{
    // max_digits10 digits make the text round trip of a double exact
    const int oldPrecision =
        os.precision(std::numeric_limits<scalar>::max_digits10);

    os.writeEntry("time", runTime_.value());
    motion_->state().write(os);
    os.writeEntry("couplingIterations", iterations_);
    os.writeEntry("couplingResidual", residual_);

    os.precision(oldPrecision);
}


void Foam::bodyMotions::sixDoFBody::readState(const dictionary& dict, const scalar t)
{
    const scalar tState = dict.get<scalar>("time");
    if (mag(tState - t) > 1e-9*max(mag(t), 1))
    {
        FatalIOErrorInFunction(dict)
            << "The body state in " << dict.name() << " is at time "
            << tState << ", the run restarts at " << t << exit(FatalIOError);
    }
    for (const word key : {"centreOfRotation", "orientation", "velocity"})
    {
        if (!dict.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "The body state " << dict.name() << " has no '" << key
                << "' entry" << exit(FatalIOError);
        }
    }
    motion_.reset(new sixDoFRigidBodyMotion(dict_, dict, runTime_));
}


// ************************************************************************* //
