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

    Coupling: the first call of a time step (the predictor, the only one
    of an explicit solver such as overPimpleDyMFoam) starts the step from
    the last state with the last force and moment, relaxed by
    accelerationRelaxation. Every further call (overSwimFoam's outer
    correctors) is a coupling iteration, by one of two methods:

      - quasiNewton (default): the generalized load is iterated to the
        fixed point of the unrelaxed coupling by interfaceQuasiNewton
        (IQN-ILS), the motion solving these iterations with relaxation 1.
        The load is scaled to generalized accelerations in the body frame
        of the step's start Q0,

            x = (Q0^T F/m, (Q0^T tau)_i/sqrt(m I_i))     [m/s^2]

        (tau about the centre of rotation, I_i the principal moments): the
        linear acceleration, and the angular acceleration times the
        radius of gyration sqrt(I_i/m), so that surge, sway and yaw count
        alike and |x|^2 m is the load's norm F^2/m + sum tau_i^2/I_i in the
        inverse mass metric. The residual is |H(x) - x| of the guess the
        flow was solved with; once it is within the tolerance, the body
        takes the newest load unrelaxed, so that its state satisfies the
        equation of motion with the final force. The first guess is the
        predictor's load, r x(F, tau) + (1 - r) x(m a, Q0 tau_body) of the
        last solve for accelerationRelaxation r (exactly so without
        restraints; 1, the default, suits quasiNewton). All ranks take the
        master's guess.
      - relaxation: the step is re-solved with the latest force and
        moment, relaxed by accelerationRelaxation; the residual is the
        change of the linear acceleration.

    The iterations stop at the tolerance or after maxIterations.

    The state (centre of rotation, orientation, velocity, acceleration,
    angular momentum, torque; with reuse the secant pairs) is written at
    full precision with every time and read back on restart.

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
            tolerance       1e-5;           // on the residual [m/s^2] > 0
            maxIterations   20;             // >= 1
            method          quasiNewton;    // optional: quasiNewton
                                            // (default) | relaxation
            initialRelaxation 0.1;          // quasiNewton, optional:
            filter          1e-2;           // interfaceQuasiNewton
            reuse           0;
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
#include "interfaceQuasiNewton.H"
#include "sixDoFRigidBodyMotion.H"
#include "Enum.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyMotions
{

class sixDoFBody
:
    public bodyMotion
{
public:

    //- Coupling iteration methods
    enum class couplingMethod
    {
        quasiNewton,
        relaxation
    };

    static const Enum<couplingMethod> couplingMethodNames;


private:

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

        //- Residual of the last coupling iteration [m/s^2]
        scalar residual_;

        //- The coupling accelerator (quasiNewton; null for relaxation)
        autoPtr<interfaceQuasiNewton> quasiNewton_;

        //- The dictionary's accelerationRelaxation (the predictor's)
        const scalar accelerationRelaxation_;

        //- The body dictionary with accelerationRelaxation 1, for the
        //  quasiNewton iterations
        dictionary unrelaxedDict_;

        //- Whether the motion relaxes with accelerationRelaxation (else 1)
        bool relaxed_;

        //- Body frame of the time step's start, Q0
        tensor frame_;

        //- The load (scaled) the motion holds in the current time step
        interfaceQuasiNewton::vectorType guess_;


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

        //- The motion relaxed by accelerationRelaxation, or not
        void relax(const bool relaxed);

        //- Force and torque about the centre of rotation, scaled (frame_)
        interfaceQuasiNewton::vectorType scaled
        (
            const vector& force,
            const vector& torque
        ) const;

        //- The force and torque of a scaled load
        Pair<vector> unscaled(const interfaceQuasiNewton::vectorType& x) const;

        //- Start a quasiNewton time step from the motion after newTime:
        //  the scaled load the predictor acts with
        void startStep(const vector& force, const vector& torque);

        //- A quasiNewton coupling iteration with the load of the guess
        void iterate(const vector& force, const vector& torque, const scalar dt);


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
