/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::bodyMotion

Description
    Base class of the swimmer's rigid-body motion along its swimming
    direction e, selected by `body { type ...; }` in swimmerMotionCoeffs:
      - fixed:      tethered, the body does not move (default);
      - prescribed: towed at a speed given as a Function1 of time;
      - surge:      free in surge, Newmark integration of the fluid force
                    and the restraints, with strong-coupling iterations;
      - sixDoF:     OpenFOAM's sixDoFRigidBodyMotion (its constraints,
                    restraints and solvers) under the fluid force and moment.

    The motion solver deforms the body at its initial placement and place()
    carries the deformed points rigidly to the body's current placement:
    x = c(t) + R(t) (X + d - c0), which for the one-degree-of-freedom bodies
    is a translation along e.

    The motion solver calls update() once per call of its solve(): the first
    call of a time step (newStep) advances from the last committed state, the
    further calls of the same step (outer correctors of overSwimFoam) are
    coupling iterations with the latest fluid force.

    Bodies with a dynamic state write it into every time directory's
    uniform/ folder and read it back on restart; a missing state there is an
    error.

SourceFiles
    bodyMotion.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotion_H
#define bodyMotion_H

#include "checkedDict.H"
#include "runTimeSelectionTables.H"
#include "vector.H"
#include "Ostream.H"
#include "pointField.H"
#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

class bodyMotion
{
    // Private data

        //- Unit swimming direction
        const vector direction_;


public:

    //- Runtime type information
    TypeName("bodyMotion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            bodyMotion,
            dictionary,
            (
                const checkedDict& dict,
                const vector& direction,
                const Time& runTime
            ),
            (dict, direction, runTime)
        );


    // Constructors

        bodyMotion(const checkedDict& dict, const vector& direction);


    // Selectors

        //- The body of swimmerMotionCoeffs (its 'body' dictionary, or
        //  fixed if there is none); direction: the default swimming
        //  direction, which 'direction' in the body dictionary overrides
        static autoPtr<bodyMotion> New
        (
            const checkedDict& coeffs,
            const vector& defaultDirection,
            const Time& runTime
        );


    //- Destructor
    virtual ~bodyMotion() = default;


    // Member Functions

        //- Unit swimming direction
        const vector& direction() const
        {
            return direction_;
        }

        //- Position along the direction (from the reference) [m]
        virtual scalar position() const = 0;

        //- Speed along the direction [m/s]
        virtual scalar speed() const = 0;

        //- Acceleration along the direction [m/s^2]
        virtual scalar acceleration() const = 0;

        //- Rigid displacement of the body
        vector displacement() const
        {
            return position()*direction_;
        }

        //- Translation of the body from its initial placement, in all
        //  directions (the centre of mass for a free body); what a
        //  background that follows the body moves by
        virtual vector translation() const
        {
            return displacement();
        }

        //- Rotation of the body from its initial orientation
        virtual tensor rotation() const
        {
            return tensor::I;
        }

        //- Angular velocity in the global frame [rad/s] (zero for a body
        //  that does not rotate)
        virtual vector angularVelocity() const
        {
            return Zero;
        }

        //- Carry points of the body at its initial placement to its
        //  current placement (a translation by displacement() unless the
        //  body rotates)
        virtual void place(pointField& points) const
        {
            points += displacement();
        }

        //- Move to time t (step dt) under the fluid force and its moment
        //  about the global origin; newStep: the first call of this time
        //  step
        virtual void update
        (
            const scalar t,
            const scalar dt,
            const vector& force,
            const vector& moment,
            const bool newStep
        ) = 0;

        //- Coupling iterations done in this time step
        virtual label couplingIterations() const
        {
            return 0;
        }

        //- Last coupling residual of the acceleration [m/s^2]
        virtual scalar couplingResidual() const
        {
            return 0;
        }

        //- Is the coupling converged (always for kinematic bodies)
        virtual bool converged() const
        {
            return true;
        }

        //- Is the body held in place (tethered: its swimming speed is that
        //  of the free stream)
        virtual bool tethered() const
        {
            return false;
        }

        //- Does the body carry state that a restart needs
        virtual bool hasState() const
        {
            return false;
        }

        //- Write the state entries at full precision
        virtual void writeState(Ostream&) const
        {}

        //- Read the state of a restart at time t
        virtual void readState(const dictionary&, const scalar t)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
