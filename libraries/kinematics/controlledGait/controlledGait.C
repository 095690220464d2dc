/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "controlledGait.H"
#include "kinematicsInput.H"
#include "mathematicalConstants.H"
#include "vector.H"

#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;
using Foam::vector;
using inputs = Foam::controlledGait::inputs;

//- Frequency, amplitude and bias as a vector (the state's entries; the
//  wavelength has entries of its own)
vector toVector(const inputs& u)
{
    return vector(u.frequency, u.amplitude, u.bias);
}

inputs toInputs(const vector& v, const scalar wavelength)
{
    return {v.x(), v.y(), v.z(), wavelength};
}

}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::controlledGait::controlledGait
(
    const checkedDict& dict,
    const scalar frequency0
)
:
    frequency0_(frequency0),
    blendPeriods_
    (
        kinematicsInput::readOrDefault
        (
            dict.subOrEmptyDict("gait"), "blend", 0.25,
            kinematicsInput::positive()
        )
    ),
    active_(false),
    t0_(0),
    phase0_(0),
    frequency_(frequency0),
    amplitude_(1),
    bias_(0),
    wavelength_(1),
    target_(nominal()),
    wavelengthControllable_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::controlledGait::blendAt
(
    const scalar t,
    inputs& value,
    inputs& rate
) const
{
    const scalar tau = t - t0_;
    frequency_.valueAndRate(tau, value.frequency, rate.frequency);
    amplitude_.valueAndRate(tau, value.amplitude, rate.amplitude);
    bias_.valueAndRate(tau, value.bias, rate.bias);
    wavelength_.valueAndRate(tau, value.wavelength, rate.wavelength);
}


Foam::controlledGait::inputs Foam::controlledGait::values(const scalar t) const
{
    inputs value, rate;
    blendAt(t, value, rate);
    return value;
}


Foam::controlledGait::inputs Foam::controlledGait::rates(const scalar t) const
{
    inputs value, rate;
    blendAt(t, value, rate);
    return rate;
}


Foam::scalar Foam::controlledGait::phase(const scalar t) const
{
    if (!active_)
    {
        return constant::mathematical::twoPi*frequency0_*t;
    }
    return
        phase0_
      + constant::mathematical::twoPi*frequency_.integral(t - t0_);
}


void Foam::controlledGait::setTarget(const scalar t, const inputs& target)
{
    if
    (
        !std::isfinite(target.frequency) || !(target.frequency > 0)
     || !std::isfinite(target.amplitude) || !(target.amplitude >= 0)
     || !std::isfinite(target.bias)
     || !std::isfinite(target.wavelength) || !(target.wavelength > 0)
    )
    {
        FatalErrorInFunction
            << "Gait target at t = " << t << ": frequency "
            << target.frequency << " Hz (must be > 0), amplitude "
            << target.amplitude << " (must be >= 0), bias " << target.bias
            << " (must be finite), wavelength " << target.wavelength
            << " (must be > 0). Check the controller's limits"
            << exit(FatalError);
    }
    if (!wavelengthControllable_ && target.wavelength != 1)
    {
        FatalErrorInFunction
            << "Gait target at t = " << t << ": wavelength scale "
            << target.wavelength << ", but the kinematics model has no"
            << " body wave whose wavelength a controller can change (only"
            << " travellingWave has): leave the wavelength at 1"
            << exit(FatalError);
    }

    // The same target again (an agent repeating its action, a controller
    // held at a limit) keeps the blend under way: it ends as scheduled
    if
    (
        active_
     && target.frequency == target_.frequency
     && target.amplitude == target_.amplitude
     && target.bias == target_.bias
     && target.wavelength == target_.wavelength
    )
    {
        return;
    }

    inputs now, nowRate;
    blendAt(t, now, nowRate);
    const scalar tau = t - t0_;
    const scalar T = blendPeriods_/now.frequency;
    const auto next = [&](const inputBlend& u, const scalar v0,
        const scalar m0, const scalar v1)
    {
        return inputBlend(v0, m0, v1, T, u.heading(tau));
    };

    phase0_ = phase(t);
    t0_ = t;
    frequency_ =
        next(frequency_, now.frequency, nowRate.frequency, target.frequency);
    amplitude_ =
        next(amplitude_, now.amplitude, nowRate.amplitude, target.amplitude);
    bias_ = next(bias_, now.bias, nowRate.bias, target.bias);
    wavelength_ =
        next
        (
            wavelength_, now.wavelength, nowRate.wavelength,
            target.wavelength
        );
    target_ = target;
    active_ = true;
}


void Foam::controlledGait::writeState(Ostream& os) const
{
    const auto oldPrecision =
        os.precision(std::numeric_limits<scalar>::max_digits10);

    os.beginBlock("gait");
    os.writeEntry("active", active_);
    os.writeEntry("t0", t0_);
    os.writeEntry("duration", frequency_.blendTime());
    os.writeEntry("phase0", phase0_);
    os.writeEntry
    (
        "start",
        vector(frequency_.start(), amplitude_.start(), bias_.start())
    );
    os.writeEntry
    (
        "startRate",
        vector
        (
            frequency_.startRate(), amplitude_.startRate(), bias_.startRate()
        )
    );
    os.writeEntry("target", toVector(target_));
    os.writeEntry
    (
        "bound",
        vector(frequency_.bound(), amplitude_.bound(), bias_.bound())
    );
    os.writeEntry("startWavelength", wavelength_.start());
    os.writeEntry("startWavelengthRate", wavelength_.startRate());
    os.writeEntry("targetWavelength", target_.wavelength);
    os.writeEntry("boundWavelength", wavelength_.bound());
    os.endBlock();

    os.precision(oldPrecision);
}


void Foam::controlledGait::readState(const dictionary& dict)
{
    const dictionary& d = dict.subDict("gait");
    active_ = d.get<bool>("active");
    t0_ = d.get<scalar>("t0");
    const scalar T = d.get<scalar>("duration");
    phase0_ = d.get<scalar>("phase0");
    // A state without the wavelength's entries: the wavelength as given;
    // without the bounds: the stop of an input moving away is not limited
    const inputs start =
        toInputs
        (
            d.get<vector>("start"), d.getOrDefault<scalar>("startWavelength", 1)
        );
    const inputs rate =
        toInputs
        (
            d.get<vector>("startRate"),
            d.getOrDefault<scalar>("startWavelengthRate", 0)
        );
    target_ =
        toInputs
        (
            d.get<vector>("target"),
            d.getOrDefault<scalar>("targetWavelength", 1)
        );
    const inputs unlimited
    {
        start.frequency + rate.frequency*T/3,
        start.amplitude + rate.amplitude*T/3,
        start.bias + rate.bias*T/3,
        start.wavelength + rate.wavelength*T/3
    };
    const inputs bound =
        toInputs
        (
            d.getOrDefault<vector>("bound", toVector(unlimited)),
            d.getOrDefault<scalar>("boundWavelength", unlimited.wavelength)
        );
    frequency_ =
        inputBlend
        (
            start.frequency, rate.frequency, target_.frequency, T,
            bound.frequency
        );
    amplitude_ =
        inputBlend
        (
            start.amplitude, rate.amplitude, target_.amplitude, T,
            bound.amplitude
        );
    bias_ = inputBlend(start.bias, rate.bias, target_.bias, T, bound.bias);
    wavelength_ =
        inputBlend
        (
            start.wavelength, rate.wavelength, target_.wavelength, T,
            bound.wavelength
        );
}


// ************************************************************************* //
