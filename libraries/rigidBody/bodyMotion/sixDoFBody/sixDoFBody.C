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

const Foam::Enum<Foam::bodyMotions::sixDoFBody::couplingMethod>
Foam::bodyMotions::sixDoFBody::couplingMethodNames
({
    {couplingMethod::quasiNewton, "quasiNewton"},
    {couplingMethod::relaxation, "relaxation"}
});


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


void Foam::bodyMotions::sixDoFBody::relax(const bool relaxed)
{
    if (relaxed == relaxed_)
    {
        return;
    }
    relaxed_ = relaxed;
    if (accelerationRelaxation_ != 1)
    {
        // The motion re-reads its parameters, restraints and constraints
        // (stateless in v1912), reporting the constraints: not every
        // iteration
        const int level = messageStream::level;
        messageStream::level = 0;
        motion_->read(relaxed ? dict_ : unrelaxedDict_);
        messageStream::level = level;
    }
}


Foam::interfaceQuasiNewton::vectorType Foam::bodyMotions::sixDoFBody::scaled
(
    const vector& force,
    const vector& torque
) const
{
    const scalar m = motion_->mass();
    const diagTensor& I = motion_->momentOfInertia();
    const vector f(frame_.T() & force);
    const vector tau(frame_.T() & torque);

    interfaceQuasiNewton::vectorType x(6);
    x << f.x()/m, f.y()/m, f.z()/m,
        tau.x()/sqrt(m*I.xx()), tau.y()/sqrt(m*I.yy()), tau.z()/sqrt(m*I.zz());
    return x;
}


Foam::Pair<Foam::vector> Foam::bodyMotions::sixDoFBody::unscaled
(
    const interfaceQuasiNewton::vectorType& x
) const
{
    const scalar m = motion_->mass();
    const diagTensor& I = motion_->momentOfInertia();
    const vector f(m*x(0), m*x(1), m*x(2));
    const vector tau
    (
        sqrt(m*I.xx())*x(3), sqrt(m*I.yy())*x(4), sqrt(m*I.zz())*x(5)
    );
    return Pair<vector>(frame_ & f, frame_ & tau);
}


void Foam::bodyMotions::sixDoFBody::startStep
(
    const vector& force,
    const vector& torque
)
{
    frame_ = motion_->orientation();
    quasiNewton_->newStep();
    relax(true);

    // The predictor's accelerations, r (F/m, Q0^T tau) + (1 - r) (a, tau)
    // of the last solve: the load it acts with, in the absence of restraints
    // (exactly so for r = 1)
    const scalar r = accelerationRelaxation_;
    guess_ = scaled(force, torque);
    if (r != 1)
    {
        const scalar m = motion_->mass();
        const vector last(frame_ & motion_->state().tau());
        guess_ = r*guess_ + (1 - r)*scaled(m*motion_->state().a(), last);
    }
}


void Foam::bodyMotions::sixDoFBody::iterate
(
    const vector& force,
    const vector& torque,
    const scalar dt
)
{
    const interfaceQuasiNewton::vectorType load(scaled(force, torque));
    const interfaceQuasiNewton::vectorType next(quasiNewton_->next(guess_, load));

    // The master's decision for every rank (their loads are the same
    // reduced ones)
    scalarList x(next.data(), next.data() + next.size());
    residual_ = (load - guess_).norm();
    if (residual_ <= tolerance_)
    {
        // Converged: the newest load, unrelaxed
        x = scalarList(load.data(), load.data() + load.size());
    }
    Pstream::scatter(x);
    Pstream::scatter(residual_);
    guess_ = Eigen::Map<const interfaceQuasiNewton::vectorType>(x.cdata(), x.size());

    relax(false);
    const Pair<vector> applied(unscaled(guess_));
    motion_->update
    (
        false, applied.first(), applied.second(), dt, runTime_.deltaT0Value()
    );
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
    residual_(0),
    accelerationRelaxation_
    (
        dict_.getOrDefault<scalar>("accelerationRelaxation", 1)
    ),
    unrelaxedDict_(dict_),
    relaxed_(true),
    frame_(initialOrientation_),
    guess_(interfaceQuasiNewton::vectorType::Zero(6))
{
    const checkedDict coupling(dict.subDict("coupling"));
    const couplingMethod method = kinematicsInput::readEnumOrDefault
    (
        couplingMethodNames, coupling, "method", couplingMethod::quasiNewton
    );
    if (method == couplingMethod::quasiNewton)
    {
        quasiNewton_.reset(new interfaceQuasiNewton(coupling));
    }
    unrelaxedDict_.set("accelerationRelaxation", scalar(1));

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
    // OpenFOAM's motion takes the moment about its centre of rotation
    const vector torque = moment - (motion_->centreOfRotation() ^ force);

    if (newStep)
    {
        motion_->newTime();
        iterations_ = 0;
        if (quasiNewton_)
        {
            startStep(force, torque);
        }
    }
    else if (iterations_ >= maxIterations_)
    {
        // Past maxIterations the body keeps its last solve (not converged)
        return;
    }
    else
    {
        ++iterations_;
        if (quasiNewton_)
        {
            iterate(force, torque, dt);
            return;
        }
    }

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
    if (quasiNewton_)
    {
        quasiNewton_->write(os);
    }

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
    relaxed_ = true;
    if (quasiNewton_)
    {
        quasiNewton_->read(dict);
    }
}


// ************************************************************************* //
