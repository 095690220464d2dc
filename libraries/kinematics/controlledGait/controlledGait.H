/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::controlledGait

Description
    The controllable inputs of a swimmer's gait and their history in a run:
    frequency f, amplitude scale A (multiplies the model's envelope, 1 =
    as given), turning bias b (a model's asymmetry: the midline's
    curvature offset of travellingWave) and wavelength scale W (multiplies
    the body wave's wavelength, 1 = as given; travellingWave only, a
    model without a body wave refuses W != 1). A controller sets new targets at
    any time; every input then moves from its current value and rate to
    the target with zero rate at the end, over a blend time of 'blend'
    periods of the current frequency (inputBlend: a cubic Hermite where it
    is monotone; an input arriving fast, or moving away from the new
    target, comes to rest without passing the target or the value it was
    heading for), so that the inputs and their rates are continuous, and
    with them the body's position and velocity, and an input stays within
    the range of the targets it was given (a controller's limits bound the
    applied input). A new target during a blend starts a new blend from
    where the last one is; the same target again changes nothing (the
    blend under way ends as scheduled).

    The phase is the integral of the frequency, phi(t) = 2 pi int_0^t f dt,
    integrated exactly (the blend's antiderivative), not 2 pi f t: a
    frequency change does not jump the body. The kinematics evaluate the
    model at its own time tau = phi/(2 pi f0) (f0 the dictionary's
    frequency), velocities times dtau/dt = f/f0. The wavelength's rate
    enters the body wave's velocity (the wave number k = k0/W changes in
    time: d/dt sin(k x - omega t) has the term x dk/dt), so the motion is
    continuous in position and velocity through a wavelength change too.

    Until the first target (no controller) the gait is inactive and the
    kinematics are exactly those of the fixed gait.

    The state (the current blend) is written at full precision and read on
    restart (writeState, readState): a restart continues exactly.

Usage
    Optional sub-dictionary of the kinematics dictionary:
    \verbatim
    gait
    {
        blend       0.25;       // blend time [periods], > 0, default 0.25
    }
    \endverbatim

SourceFiles
    controlledGait.C

\*---------------------------------------------------------------------------*/

#ifndef controlledGait_H
#define controlledGait_H

#include "checkedDict.H"
#include "inputBlend.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class controlledGait
{
public:

    //- The controllable inputs (or their rates of change)
    struct inputs
    {
        //- Frequency f [Hz]
        scalar frequency;

        //- Amplitude scale A [-]
        scalar amplitude;

        //- Turning bias b [-]
        scalar bias;

        //- Wavelength scale W [-] (1 for initialisers of three inputs)
        scalar wavelength = 1;
    };


private:

    // Private data

        //- The dictionary's frequency f0 [Hz]
        scalar frequency0_;

        //- Blend time in periods of the frequency at the blend's start
        scalar blendPeriods_;

        //- Has a target been set
        bool active_;

        //- Start time t0 of the current blend [s]
        scalar t0_;

        //- Phase at t0 [rad]
        scalar phase0_;

        //- Frequency, amplitude, bias and wavelength along the blend
        inputBlend frequency_;
        inputBlend amplitude_;
        inputBlend bias_;
        inputBlend wavelength_;

        //- The last target set
        inputs target_;

        //- Does the kinematics model have a wavelength to change
        bool wavelengthControllable_;


public:

    // Constructors

        //- From the kinematics dictionary (its optional 'gait') and the
        //  dictionary's frequency f0
        controlledGait(const checkedDict& dict, const scalar frequency0);


    // Member Functions

        //- Has a controller set a target (else the gait is the fixed one)
        bool active() const
        {
            return active_;
        }

        //- The fixed gait's inputs: f0, A = 1, b = 0, W = 1
        inputs nominal() const
        {
            return {frequency0_, 1, 0, 1};
        }

        //- The kinematics model has a body wave whose wavelength the
        //  scale W multiplies (else a target W != 1 is an error)
        void allowWavelength()
        {
            wavelengthControllable_ = true;
        }

        bool wavelengthControllable() const
        {
            return wavelengthControllable_;
        }

        //- The dictionary's frequency f0 [Hz]
        scalar frequency0() const
        {
            return frequency0_;
        }

        //- The last target set
        const inputs& target() const
        {
            return target_;
        }

        //- Inputs at time t
        inputs values(const scalar t) const;

        //- Their rates at time t [1/s]
        inputs rates(const scalar t) const;

        //- Both at once
        void blendAt(const scalar t, inputs& value, inputs& rate) const;

        //- Phase 2 pi int_0^t f dt at time t [rad]
        scalar phase(const scalar t) const;

        //- Blend from the inputs at time t to target. FatalError for a
        //  frequency <= 0, an amplitude < 0, a wavelength <= 0 (or != 1
        //  for a model without a body wave) or a non-finite value
        void setTarget(const scalar t, const inputs& target);

        //- Write the state at full precision
        void writeState(Ostream& os) const;

        //- Read the state written by writeState
        void readState(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
