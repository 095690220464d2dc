/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::inputBlend

Description
    One controllable gait input on its way from its value v0 and rate m0
    (at the blend's start) to a target v1, reached with zero rate: value and
    rate continuous, and the value never outside the range of the values it
    has been heading for. A curve that takes the shortest blend time T
    alone (the cubic Hermite from (v0, m0) to (v1, 0)) overshoots v1 when
    the input arrives fast (m0 T > 3 (v1 - v0)), and a controller's target
    held at its limit would be passed; so, with s = tau/T:

    - m0 = 0, or m0 towards v1 with alpha = m0 T/(v1 - v0) <= 3: the cubic
      Hermite from (v0, m0) to (v1, 0) over T (monotone for alpha in
      [0, 3]);
    - m0 towards v1 with alpha > 3: v = v0 + (v1 - v0)(1 - (1 - s)^alpha),
      monotone, initial rate m0, zero rate at s = 1 (equal to the Hermite
      at alpha = 3);
    - m0 away from v1 (or v1 = v0, m0 != 0): the input first comes to
      rest, v = v0 + D(1 - (1 - tau/T1)^3) with D = m0 T1/3 over a stop
      time T1 = min(T, 3 |bound - v0|/|m0|), so that it stops no further
      than 'bound' (the value it was heading for), then goes from there to
      v1 along the Hermite with zero end rates over T.

    The integral of the value from the start is exact (the frequency's
    phase); after the blend the input stays at v1.

SourceFiles
    inputBlend.C

\*---------------------------------------------------------------------------*/

#ifndef inputBlend_H
#define inputBlend_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class inputBlend
{
    // Private data

        //- Value and rate at the start, the target
        scalar v0_, m0_, v1_;

        //- Blend time of the approach [s]
        scalar T_;

        //- The value the input was heading for at the start (limits the
        //  stop of an input moving away from the target)
        scalar bound_;

        //- Stop time T1 [s] (0: no stop piece) and the value it ends at
        scalar stopTime_;
        scalar stopValue_;

        //- Exponent of the approach's power curve (0: the Hermite)
        scalar power_;


    // Private Member Functions

        //- Value, rate and the integral of the value from the start
        struct sample
        {
            scalar value, rate, integral;
        };

        //- The approach (after the stop piece) at tau [s] from its start
        sample approach(const scalar tau) const;

        //- The blend at tau [s] since the start
        sample at(const scalar tau) const;


public:

    // Constructors

        //- At rest at v
        explicit inputBlend(const scalar v = 0);

        //- From (v0, m0) to v1 over T [s] (> 0); bound: the value the
        //  input was heading for (v0 + m0 T/3 when unknown: no limit)
        inputBlend
        (
            const scalar v0,
            const scalar m0,
            const scalar v1,
            const scalar T,
            const scalar bound
        );


    // Member Functions

        //- The value at tau [s] since the start
        scalar value(const scalar tau) const;

        //- Its rate [1/s]
        scalar rate(const scalar tau) const;

        //- Value and rate at once
        void valueAndRate
        (
            const scalar tau,
            scalar& value,
            scalar& rate
        ) const;

        //- int_0^tau value dt
        scalar integral(const scalar tau) const;

        //- The value the input is heading for at tau (the stop value
        //  during a stop, else the target)
        scalar heading(const scalar tau) const;

        //- Time from the start to the target [s]
        scalar duration() const
        {
            return stopTime_ + T_;
        }

        //- The start's value, rate, the target, the bound
        scalar start() const
        {
            return v0_;
        }

        scalar startRate() const
        {
            return m0_;
        }

        scalar target() const
        {
            return v1_;
        }

        scalar bound() const
        {
            return bound_;
        }

        //- Blend time of the approach [s]
        scalar blendTime() const
        {
            return T_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
