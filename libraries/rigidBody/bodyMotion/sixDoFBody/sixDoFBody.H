/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::bodyMotions::sixDoFBody

Description
    The swimmer as a free rigid body in up to six degrees of freedom,
    integrated by OpenFOAM's sixDoFRigidBodyMotion with its own constraints,
    restraints and solvers (Newmark, symplectic, CrankNicolson), under the
    fluid force and moment on the body patches. swimFoam deforms the body in
    its body frame at the initial placement; place() then applies the rigid
    motion x = c(t) + Q(t) Q0^T (X + d - c0).

    position(), speed() and acceleration() report the centre of mass along
    the swimming direction (the default direction: head first), which is
    what the body history and the swimmingPerformance function object use.

    Coupling: the first call of a time step starts the step from the last
    state; every further call (overSwimFoam's outer correctors) re-solves
    the step with the latest force and moment, relaxed by
    accelerationRelaxation, until the linear acceleration changes by less
    than the tolerance or maxIterations is reached.

    The state (centre of rotation, orientation, velocity, acceleration,
    angular momentum, torque) is written at full precision with every time
    and read back on restart.

Usage
    \verbatim
    body
    {
        type            sixDoF;
        mass            12;                 // [kg] > 0
        centreOfMass    (0.2 0 0);          // [m]
        momentOfInertia (0.05 0.2 0.2);     // principal [kg m^2], each > 0
        orientation     (1 0 0 0 1 0 0 0 1);    // optional, default I
        velocity        (0 0 0);            // optional initial velocity
        accelerationRelaxation  0.8;        // optional, default 1
        solver          { type Newmark; }   // sixDoFSolver: Newmark,
                                            // symplectic, CrankNicolson
        constraints                         // optional, OpenFOAM's types
        {
            surgeHeave  { sixDoFRigidBodyMotionConstraint plane;
                          normal (0 0 1); }
            yawOnly     { sixDoFRigidBodyMotionConstraint axis;
                          axis (0 0 1); }
        }
        restraints      { }                 // optional, OpenFOAM's types
        coupling                            // used by overSwimFoam
        {
            tolerance       1e-5;           // on |delta a| [m/s^2] > 0
            maxIterations   20;             // >= 1
        }
    }
    \endverbatim

SourceFiles
    sixDoFBody.C

\*---------------------------------------------------------------------------*/

#ifndef bodyMotions_sixDoFBody_H
#define bodyMotions_sixDoFBody_H

#include "checkedDict.H"
#include "bodyMotion.H"
#include "sixDoFRigidBodyMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyMotions
{

class sixDoFBody
:
    public bodyMotion
{
    // Private data

        //- The body dictionary (OpenFOAM's motion reads its parameters)
        const dictionary dict_;

        const Time& runTime_;

        autoPtr<sixDoFRigidBodyMotion> motion_;

        //- Orientation at the start, Q0
        const tensor initialOrientation_;

        //- Coupling convergence: tolerance on |delta a| [m/s^2]
        const scalar tolerance_;

        const label maxIterations_;

        //- Solves of the current time step after its first
        label iterations_;

        //- Change of the acceleration in the last coupling iteration
        scalar residual_;


    // Private Member Functions

        //- The body dictionary, checked: mass, moment of inertia, solver
        static const dictionary& checked(const checkedDict& dict);

        //- OpenFOAM's motion skips the acceleration relaxation in the first
        //  solve of a process (a static flag), whichever body that is. A
        //  solve of a scratch body, whose result is discarded, clears the
        //  flag before this body's first solve, so that every solve is
        //  relaxed and a restarted run continues exactly as the
        //  uninterrupted one.
        void primeRelaxation() const;


public:

    //- Runtime type information
    TypeName("sixDoF");


    // Constructors

        sixDoFBody
        (
            const checkedDict& dict,
            const vector& direction,
            const Time& runTime
        );


    // Member Functions

        //- The rigid-body motion
        const sixDoFRigidBodyMotion& motion() const
        {
            return *motion_;
        }

        virtual scalar position() const;

        virtual scalar speed() const;

        virtual scalar acceleration() const;

        //- Translation of the centre of mass
        virtual vector translation() const;

        virtual tensor rotation() const;

        //- sixDoFRigidBodyMotion's angular velocity
        virtual vector angularVelocity() const;

        virtual void place(pointField& points) const;

        virtual void update
        (
            const scalar t,
            const scalar dt,
            const vector& force,
            const vector& moment,
            const bool newStep
        );

        virtual label couplingIterations() const
        {
            return iterations_;
        }

        virtual scalar couplingResidual() const
        {
            return residual_;
        }

        virtual bool converged() const
        {
            return iterations_ > 0 && residual_ <= tolerance_;
        }

        virtual bool hasState() const
        {
            return true;
        }

        virtual void writeState(Ostream& os) const;

        virtual void readState(const dictionary& dict, const scalar t);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bodyMotions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
