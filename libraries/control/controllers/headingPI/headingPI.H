/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::swimControllers::headingPI

Description
    Holds a swimmer's yaw (its rotation about the kinematics' vertical axis,
    swimObservation) to a target psi*(t) (any Function1 of time, degrees)
    by the gait's turning bias b, with a PI law (piLoop: gains, limits,
    anti-windup) and an optional yaw-rate feedback kd:

        e = wrap(psi*(t) - psi) in (-pi, pi],
        b = clamp(kp e + I - kd r, min, max)

    r the body's yaw rate (its angular velocity about the vertical axis).
    The rate term damps the turn (the yaw responds to the bias like a
    damped integrator, the PI law alone overshoots); it acts on the measured
    rate, not the error's, so a step of the command does not kick the bias.

    Needs a body free to yaw: sixDoF with planar constraints. Which sign of
    b turns the swimmer which way depends on the model: give the gains the
    sign that turns the swimmer towards the target (a wrong sign drives the
    yaw away, to a limit). travellingWave: b > 0 bends the midline towards
    +eta and turns the swimmer clockwise about the vertical axis (measured
    on carangiform2D free in sixDoF, overSwimFoam: b = +0.1 and -0.1 gave
    period-mean yaws of -0.050 and +0.064 rad after 2.5 s): negative
    gains.

Usage
    In swimmerMotionCoeffs:
    \verbatim
    controller
    {
        type        headingPI;
        yaw         constant 30;        // psi*(t) [deg]
        kp          -2;                 // [1/rad]
        ki          -0.5;               // [1/(rad s)], the sign of kp
        kd          -0.3;               // optional [s/rad], the sign of
                                        // kp, default 0
        min         -0.5;               // bias limits
        max         0.5;
        interval    0;                  // optional, see swimController
    }
    \endverbatim

SourceFiles
    headingPI.C

\*---------------------------------------------------------------------------*/

#ifndef swimControllers_headingPI_H
#define swimControllers_headingPI_H

#include "checkedDict.H"
#include "piController.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace swimControllers
{

class headingPI
:
    public piController
{
    // Private data

        //- Target yaw psi*(t) [deg]
        autoPtr<Function1<scalar>> yaw_;

        //- Yaw-rate gain [s/rad]
        scalar kd_;


public:

    //- Runtime type information
    TypeName("headingPI");


    // Constructors

        headingPI
        (
            const checkedDict& dict,
            const controlledGait& gait,
            const Time& runTime
        );


    //- Destructor
    virtual ~headingPI() = default;


    // Member Functions

        //- An angle wrapped into (-pi, pi]
        static scalar wrap(const scalar angle);

        virtual controlledGait::inputs update
        (
            const swimObservation& obs,
            const scalar dt
        );

        virtual scalar reference(const scalar t) const
        {
            return yaw_->value(t);
        }

        virtual word referenceName() const
        {
            return "targetYaw [deg]";
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace swimControllers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
