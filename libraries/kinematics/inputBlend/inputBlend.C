/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "inputBlend.H"
#include "cubicHermite.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::inputBlend::inputBlend(const scalar v)
:
    inputBlend(v, 0, v, 1, v)
{}


Foam::inputBlend::inputBlend
(
    const scalar v0,
    const scalar m0,
    const scalar v1,
    const scalar T,
    const scalar bound
)
:
    v0_(v0),
    m0_(m0),
    v1_(v1),
    T_(T),
    bound_(bound),
    stopTime_(0),
    stopValue_(v0),
    power_(0)
{
    const scalar d = v1 - v0;
    if (m0 == 0)
    {
        return;
    }
    if (d == 0 || m0*d < 0)
    {
        // Moving away: stop no further than the bound (when it lies ahead)
        const scalar ahead = bound - v0;
        stopTime_ =
            ahead*m0 > 0 ? std::min(T, 3*std::abs(ahead/m0)) : T;
        stopValue_ = v0 + m0*stopTime_/3;
    }
    else if (m0*T/d > 3)
    {
        power_ = m0*T/d;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::inputBlend::sample Foam::inputBlend::approach(const scalar tau) const
{
    // The approach starts at rest after a stop piece, else at (v0, m0);
    // stopValue_ is v0 without a stop piece
    const scalar a = stopValue_;
    const scalar m = stopTime_ > 0 ? 0 : m0_;
    const scalar s = std::min(tau/T_, scalar(1));

    sample p;
    if (power_ > 0)
    {
        const scalar k = power_;
        const scalar d = v1_ - a;
        const scalar r = 1 - s;
        p.value = a + d*(1 - std::pow(r, k));
        p.rate = d*k*std::pow(r, k - 1)/T_;
        p.integral = T_*(a*s + d*(s + (std::pow(r, k + 1) - 1)/(k + 1)));
    }
    else
    {
        const cubicHermite h(s);
        const cubicHermite::ends e{a, m, v1_, 0};
        p.value = h.value(e, T_);
        p.rate = h.slope(e, T_);

        // int_0^s of the basis h00, h10, h01 (h11 has zero weight)
        const scalar s2 = s*s;
        const scalar s3 = s2*s;
        const scalar s4 = s3*s;
        p.integral =
            T_
           *(
                (s4/2 - s3 + s)*a
              + T_*(s4/4 - 2*s3/3 + s2/2)*m
              + (s3 - s4/2)*v1_
            );
    }

    if (tau >= T_)
    {
        p.value = v1_;
        p.rate = 0;
        p.integral += v1_*(tau - T_);
    }
    return p;
}


Foam::inputBlend::sample Foam::inputBlend::at(const scalar tau) const
{
    const scalar D = m0_*stopTime_/3;
    if (stopTime_ > 0 && tau < stopTime_)
    {
        const scalar r = 1 - tau/stopTime_;
        return
        {
            v0_ + D*(1 - r*r*r),
            3*D*r*r/stopTime_,
            v0_*tau + D*(tau - stopTime_*(1 - r*r*r*r)/4)
        };
    }

    sample p = approach(tau - stopTime_);
    // the stop piece's integral, int_0^T1 (v0 + D(1 - (1 - t/T1)^3)) dt
    p.integral += (v0_ + 0.75*D)*stopTime_;
    return p;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::inputBlend::value(const scalar tau) const
{
    return at(tau).value;
}


Foam::scalar Foam::inputBlend::rate(const scalar tau) const
{
    return at(tau).rate;
}


void Foam::inputBlend::valueAndRate
(
    const scalar tau,
    scalar& value,
    scalar& rate
) const
{
    const sample p = at(tau);
    value = p.value;
    rate = p.rate;
}


Foam::scalar Foam::inputBlend::integral(const scalar tau) const
{
    return at(tau).integral;
}


Foam::scalar Foam::inputBlend::heading(const scalar tau) const
{
    return stopTime_ > 0 && tau < stopTime_ ? stopValue_ : v1_;
}


// ************************************************************************* //
