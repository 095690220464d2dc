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

void Foam::inputBlend::approach
(
    const scalar tau,
    scalar& value,
    scalar& rate,
    scalar& integral
) const
{
    // The approach starts at rest after a stop piece, else at (v0, m0)
    const scalar a = stopTime_ > 0 ? stopValue_ : v0_;
    const scalar m = stopTime_ > 0 ? 0 : m0_;
    const scalar s = std::min(tau/T_, scalar(1));

    if (power_ > 0)
    {
        const scalar k = power_;
        const scalar d = v1_ - a;
        const scalar r = 1 - s;
        value = a + d*(1 - std::pow(r, k));
        rate = d*k*std::pow(r, k - 1)/T_;
        integral = T_*(a*s + d*(s + (std::pow(r, k + 1) - 1)/(k + 1)));
    }
    else
    {
        const cubicHermite h(s);
        const cubicHermite::ends e{a, m, v1_, 0};
        value = h.value(e, T_);
        rate = h.slope(e, T_);

        // int_0^s of the basis h00, h10, h01 (h11 has zero weight)
        const scalar s2 = s*s;
        const scalar s3 = s2*s;
        const scalar s4 = s3*s;
        integral =
            T_
           *(
                (s4/2 - s3 + s)*a
              + T_*(s4/4 - 2*s3/3 + s2/2)*m
              + (s3 - s4/2)*v1_
            );
    }

    if (tau >= T_)
    {
        value = v1_;
        rate = 0;
        integral += v1_*(tau - T_);
    }
}


void Foam::inputBlend::at
(
    const scalar tau,
    scalar& value,
    scalar& rate,
    scalar& integral
) const
{
    if (stopTime_ > 0 && tau < stopTime_)
    {
        const scalar D = m0_*stopTime_/3;
        const scalar r = 1 - tau/stopTime_;
        value = v0_ + D*(1 - r*r*r);
        rate = 3*D*r*r/stopTime_;
        integral = v0_*tau + D*(tau - stopTime_*(1 - r*r*r*r)/4);
        return;
    }

    approach(tau - stopTime_, value, rate, integral);
    if (stopTime_ > 0)
    {
        integral += v0_*stopTime_ + 0.75*m0_*stopTime_*stopTime_/3;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::inputBlend::value(const scalar tau) const
{
    scalar v, m, I;
    at(tau, v, m, I);
    return v;
}


Foam::scalar Foam::inputBlend::rate(const scalar tau) const
{
    scalar v, m, I;
    at(tau, v, m, I);
    return m;
}


void Foam::inputBlend::valueAndRate
(
    const scalar tau,
    scalar& value,
    scalar& rate
) const
{
    scalar I;
    at(tau, value, rate, I);
}


Foam::scalar Foam::inputBlend::integral(const scalar tau) const
{
    scalar v, m, I;
    at(tau, v, m, I);
    return I;
}


Foam::scalar Foam::inputBlend::heading(const scalar tau) const
{
    return stopTime_ > 0 && tau < stopTime_ ? stopValue_ : v1_;
}


// ************************************************************************* //
