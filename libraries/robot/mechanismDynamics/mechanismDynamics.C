/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "mechanismDynamics.H"
#include "error.H"
#include "mathematicalConstants.H"

#include <cmath>

using Foam::constant::mathematical::twoPi;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar cross(const Foam::vector2D& u, const Foam::vector2D& v)
{
    return u.x()*v.y() - u.y()*v.x();
}

}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::mechanismDynamics::generalisedInertia
(
    const scalar psi
) const
{
    const scalar rate = alphaRate(psi);
    const scalar alphaPsi = alpha(psi);
    const FixedList<scalar, sliderLinkChain::maxLinks> thetaRate =
        chain_.angleRates(alphaPsi);

    scalar J = 0;
    for (label k = 0; k < chain_.nLinks(); ++k)
    {
        const vector2D v =
            rate*chain_.pointRate(alphaPsi, k, 0.5*chain_.length(k));
        J += masses_[k]*magSqr(v) + inertias_[k]*sqr(rate*thetaRate[k]);
    }
    return J;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mechanismDynamics::mechanismDynamics
(
    const sliderLinkChain& chain,
    const fourBarLinkage& fourBar,
    const scalar crankOffset,
    const UList<scalar>& masses,
    const UList<scalar>& inertias
)
:
    chain_(chain),
    fourBar_(fourBar),
    crankOffset_(crankOffset),
    rockerMid_
    (
        0.5*(fourBar.rockerRange().first + fourBar.rockerRange().second)
    ),
    masses_(masses),
    inertias_(inertias)
{
    if
    (
        masses.size() != chain.nLinks()
     || inertias.size() != chain.nLinks()
    )
    {
        FatalErrorInFunction
            << "A mechanism of " << chain.nLinks() << " link(s) needs as many"
            << " masses and inertias, got " << masses.size() << " and "
            << inertias.size() << exit(FatalError);
    }
    forAll(masses, k)
    {
        if (!(masses[k] >= 0) || !(inertias[k] >= 0))
        {
            FatalErrorInFunction
                << "Link " << k + 1 << " has mass " << masses[k]
                << " and inertia " << inertias[k] << ", both must be >= 0"
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::mechanismDynamics::alpha(const scalar psi) const
{
    return std::remainder
    (
        fourBar_.rockerAngle(psi + crankOffset_) - rockerMid_, twoPi
    );
}


Foam::scalar Foam::mechanismDynamics::alphaRate(const scalar psi) const
{
    return fourBar_.velocityRatio(psi + crankOffset_);
}


Foam::mechanismDynamics::loadPoint Foam::mechanismDynamics::pointAt
(
    const scalar s
) const
{
    const scalar total = chain_.totalLength();
    if (!(s >= 0) || s > total*(1 + SMALL))
    {
        FatalErrorInFunction
            << "Arc length " << s << " lies outside the chain, whose links"
            << " add up to " << total << exit(FatalError);
    }

    scalar start = 0;
    for (label k = 0; k < chain_.nLinks() - 1; ++k)
    {
        if (s < start + chain_.length(k))
        {
            return {k, s - start};
        }
        start += chain_.length(k);
    }
    return {chain_.nLinks() - 1, s - start};
}


Foam::scalar Foam::mechanismDynamics::generalisedForce
(
    const scalar psi,
    const loadPoint& at,
    const planarLoad& load
) const
{
    const scalar a = alpha(psi);
    const vector2D p = chain_.point(a, at.link, at.u);
    const vector2D dp = chain_.pointRate(a, at.link, at.u);
    const scalar thetaRate = chain_.angleRates(a)[at.link];

    // The couple that keeps the load's moment about O with the force at p
    const scalar couple = load.moment - cross(p, load.force);

    return (load.force & dp) + couple*thetaRate;
}


Foam::scalar Foam::mechanismDynamics::loadTorque
(
    const scalar psi,
    const UList<loadPoint>& at,
    const UList<planarLoad>& loads
) const
{
    if (at.size() != loads.size())
    {
        FatalErrorInFunction
            << at.size() << " load points for " << loads.size() << " loads"
            << exit(FatalError);
    }

    scalar Q = 0;
    forAll(loads, j)
    {
        Q += generalisedForce(psi, at[j], loads[j]);
    }
    return -Q*alphaRate(psi);
}


Foam::scalar Foam::mechanismDynamics::weightTorque
(
    const scalar psi,
    const scalar g,
    const scalar w
) const
{
    const scalar a = alpha(psi);

    scalar Q = 0;
    for (label k = 0; k < chain_.nLinks(); ++k)
    {
        const vector2D dp = chain_.pointRate(a, k, 0.5*chain_.length(k));
        Q += masses_[k]*w*g*dp.y();
    }
    return -Q*alphaRate(psi);
}


Foam::scalar Foam::mechanismDynamics::inertiaTorque
(
    const scalar psi,
    const scalar omega
) const
{
    // Central difference of the closed-form J: O(h^2) ~ 1e-10 relative
    const scalar h = 1e-5;
    const scalar dJ =
        (generalisedInertia(psi + h) - generalisedInertia(psi - h))/(2*h);
    return 0.5*sqr(omega)*dJ;
}


// ************************************************************************* //
