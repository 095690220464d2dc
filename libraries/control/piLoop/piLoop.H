/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::piLoop

Description
    A proportional-integral law with output limits and anti-windup, the
    core of swimFoam's controllers (speedPI, headingPI):

        u_n = clamp(u0 + kp e_n + I_n + f_n, min, max)
        I_n+1 = I_n + ki e_n dt_n          unless u_n is saturated and e_n
                                           drives it further out

    (anti-windup by conditional integration: while the output is held at a
    limit the integral stops growing, so the output leaves the limit as
    soon as the error changes sign). f_n is an optional term a controller
    adds inside the limits (headingPI's yaw-rate feedback), 0 otherwise.
    With the limits out of reach, the law is the forward-Euler PI: on a first-order plant it converges to the
    continuous closed loop as dt -> 0.

    The integral I is the state: writeState and readState carry it over a
    restart.

Usage
    Entries of the controller's dictionary:
    \verbatim
    kp          0.5;        // proportional gain [input/error]
    ki          0.2;        // integral gain [input/(error s)], the sign
                            // of kp (negative gains: the input lowers
                            // the measured value)
    min         0.5;        // lower output limit
    max         2;          // upper output limit (> min)
    \endverbatim

SourceFiles
    piLoop.C

\*---------------------------------------------------------------------------*/

#ifndef piLoop_H
#define piLoop_H

#include "checkedDict.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class piLoop
{
    // Private data

        //- Gains
        scalar kp_;
        scalar ki_;

        //- Output limits
        scalar min_;
        scalar max_;

        //- Output at zero error and zero integral
        scalar u0_;

        //- Integral term I
        scalar integral_;


public:

    // Constructors

        //- From the controller's dictionary and the output at zero error
        //  u0 (FatalIOError for limits not ordered or u0 outside them)
        piLoop(const checkedDict& dict, const scalar u0);

        //- From the gains, limits and u0 directly
        piLoop
        (
            const scalar kp,
            const scalar ki,
            const scalar min,
            const scalar max,
            const scalar u0
        );


    // Member Functions

        //- Output for error e over the decision step dt (> 0), advancing
        //  the integral; feed: a term added inside the limits (a rate
        //  feedback), 0 for the PI law
        scalar update(const scalar e, const scalar dt, const scalar feed = 0);

        //- The proportional gain
        scalar kp() const
        {
            return kp_;
        }

        //- The integral term
        scalar integral() const
        {
            return integral_;
        }

        scalar min() const
        {
            return min_;
        }

        scalar max() const
        {
            return max_;
        }

        //- Write the integral at full precision as entry 'name'
        void writeState(Ostream& os, const word& name) const;

        //- Read the integral of entry 'name'
        void readState(const dictionary& dict, const word& name);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
