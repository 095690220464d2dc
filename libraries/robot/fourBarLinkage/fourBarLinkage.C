/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "fourBarLinkage.H"
#include "error.H"
#include "mathematicalConstants.H"

#include <cmath>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fourBarLinkage::fourBarLinkage
(
    const scalar crank,
    const scalar coupler,
    const scalar rocker,
    const scalar ground,
    const label assembly
)
:
    crank_(crank),
    coupler_(coupler),
    rocker_(rocker),
    ground_(ground),
    sigma_(assembly)
{
    if (!(crank > 0 && coupler > 0 && rocker > 0 && ground > 0))
    {
        FatalErrorInFunction
            << "Four-bar lengths crank " << crank << ", coupler " << coupler
            << ", rocker " << rocker << ", ground " << ground
            << ": all must be > 0" << exit(FatalError);
    }
    if (assembly != 1 && assembly != -1)
    {
        FatalErrorInFunction
            << "Four-bar assembly mode " << assembly << ": 1 or -1"
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fourBarLinkage::fullTurn() const
{
    return
        crank_ < ground_
     && std::abs(coupler_ - rocker_) <= ground_ - crank_
     && ground_ + crank_ <= coupler_ + rocker_;
}


bool Foam::fourBarLinkage::assembles(const scalar psi) const
{
    const scalar D = mag(crankPin(psi) - vector2D(ground_, 0));
    return
        D > 0
     && std::abs(coupler_ - rocker_) <= D && D <= coupler_ + rocker_;
}


Foam::vector2D Foam::fourBarLinkage::crankPin(const scalar psi) const
{
    return crank_*vector2D(std::cos(psi), std::sin(psi));
}


Foam::scalar Foam::fourBarLinkage::rockerAngle(const scalar psi) const
{
    if (!assembles(psi))
    {
        FatalErrorInFunction
            << "The four-bar (crank " << crank_ << ", coupler " << coupler_
            << ", rocker " << rocker_ << ", ground " << ground_
            << ") cannot be assembled at crank angle " << psi << " rad"
            << exit(FatalError);
    }

    const vector2D w = crankPin(psi) - vector2D(ground_, 0);
    const scalar D = mag(w);
    const scalar cosMu =
        (sqr(rocker_) + sqr(D) - sqr(coupler_))/(2*rocker_*D);

    // w points away from the motor side (w.x < 0 as r < d for a crank
    // that turns): measure its angle about pi, continuous over the turn
    return
        pi + std::atan2(-w.y(), -w.x())
      + sigma_*std::acos(max(-1.0, min(1.0, cosMu)));
}


Foam::vector2D Foam::fourBarLinkage::rockerPin(const scalar psi) const
{
    const scalar phi = rockerAngle(psi);
    return vector2D(ground_, 0) + rocker_*vector2D(std::cos(phi), std::sin(phi));
}


Foam::scalar Foam::fourBarLinkage::velocityRatio(const scalar psi) const
{
    const scalar phi = rockerAngle(psi);
    const vector2D AB = rockerPin(psi) - crankPin(psi);
    const scalar mu = std::atan2(AB.y(), AB.x());

    return crank_*std::sin(mu - psi)/(rocker_*std::sin(mu - phi));
}


std::pair<Foam::scalar, Foam::scalar> Foam::fourBarLinkage::rockerRange() const
{
    // Dead centres: A on the line M-B, at distances c + r and c - r from M
    auto rockerAt = [this](const scalar MB)
    {
        // Triangle M-O-B with sides d, l, MB: the angle at O, turned from
        // the direction O->M (angle pi) the way the assembly mode turns
        const scalar cosO =
            (sqr(ground_) + sqr(rocker_) - sqr(MB))/(2*ground_*rocker_);
        return pi + sigma_*std::acos(max(-1.0, min(1.0, cosO)));
    };

    const scalar phiOuter = rockerAt(coupler_ + crank_);
    const scalar phiInner = rockerAt(coupler_ - crank_);
    return {min(phiOuter, phiInner), max(phiOuter, phiInner)};
}


// ************************************************************************* //
