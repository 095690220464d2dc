/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "sliderLinkChain.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sliderLinkChain::sliderLinkChain
(
    const UList<scalar>& lengths,
    const scalar a,
    const scalar b
)
:
    nLinks_(lengths.size()),
    lengths_(Zero),
    a_(a),
    b_(b)
{
    if (nLinks_ < 1 || nLinks_ > maxLinks)
    {
        FatalErrorInFunction
            << "A fin mechanism has 1 to " << maxLinks << " links, got "
            << nLinks_ << exit(FatalError);
    }
    forAll(lengths, i)
    {
        if (!(lengths[i] > 0))
        {
            FatalErrorInFunction
                << "Link " << i + 1 << " has length " << lengths[i]
                << ", it must be > 0" << exit(FatalError);
        }
        lengths_[i] = lengths[i];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sliderLinkChain::totalLength() const
{
    scalar sum = 0;
    for (label i = 0; i < nLinks_; ++i)
    {
        sum += lengths_[i];
    }
    return sum;
}


bool Foam::sliderLinkChain::closes(const scalar alpha) const
{
    if (nLinks_ >= 2 && !(lengths_[0]*std::cos(alpha) > a_))
    {
        return false;
    }
    if (nLinks_ == 3)
    {
        const scalar beta = angles(alpha)[1];
        return lengths_[1]*std::cos(beta) > b_*std::cos(alpha);
    }
    return true;
}


Foam::FixedList<Foam::scalar, Foam::sliderLinkChain::maxLinks>
Foam::sliderLinkChain::angles(const scalar alpha) const
{
    const scalar L1 = lengths_[0];
    const scalar L2 = lengths_[1];

    const scalar beta =
        std::atan2(L1*std::sin(alpha), L1*std::cos(alpha) - a_);
    const scalar gamma =
        std::atan2
        (
            L2*std::sin(beta) - b_*std::sin(alpha),
            L2*std::cos(beta) - b_*std::cos(alpha)
        );

    return FixedList<scalar, maxLinks>({alpha, beta, gamma});
}


Foam::FixedList<Foam::scalar, Foam::sliderLinkChain::maxLinks>
Foam::sliderLinkChain::angleRates(const scalar alpha) const
{
    // Only the links the chain has (the others' offsets are zero)
    FixedList<scalar, maxLinks> rates({1, 0, 0});
    if (nLinks_ < 2)
    {
        return rates;
    }

    const scalar L1 = lengths_[0];
    const scalar L2 = lengths_[1];
    const scalar beta = angles(alpha)[1];

    // |r1|^2, r1 from the base slider to P1
    const scalar r1sq = sqr(L1) + sqr(a_) - 2*L1*a_*std::cos(alpha);
    const scalar betaRate = L1*(L1 - a_*std::cos(alpha))/r1sq;
    rates[1] = betaRate;
    if (nLinks_ < 3)
    {
        return rates;
    }

    // |r2|^2, r2 from the slider on link 1 to P2 (relative to P1)
    const scalar c = std::cos(beta - alpha);
    const scalar r2sq = sqr(L2) + sqr(b_) - 2*L2*b_*c;
    rates[2] = (sqr(L2)*betaRate + sqr(b_) - L2*b_*c*(1 + betaRate))/r2sq;

    return rates;
}


Foam::vector2D Foam::sliderLinkChain::point
(
    const scalar alpha,
    const label k,
    const scalar u
) const
{
    const scalar theta = angles(alpha)[k];
    return joints(alpha)[k] + u*vector2D(std::cos(theta), std::sin(theta));
}


Foam::vector2D Foam::sliderLinkChain::pointRate
(
    const scalar alpha,
    const label k,
    const scalar u
) const
{
    const FixedList<scalar, maxLinks> theta = angles(alpha);
    const FixedList<scalar, maxLinks> rate = angleRates(alpha);

    // Each link up to k carries the point round by its own rate
    vector2D v(Zero);
    for (label i = 0; i <= k; ++i)
    {
        const scalar arm = i < k ? lengths_[i] : u;
        v += arm*rate[i]*vector2D(-std::sin(theta[i]), std::cos(theta[i]));
    }
    return v;
}


Foam::List<Foam::vector2D> Foam::sliderLinkChain::joints
(
    const scalar alpha
) const
{
    const FixedList<scalar, maxLinks> theta = angles(alpha);

    List<vector2D> P(nLinks_ + 1, vector2D::zero);
    for (label i = 0; i < nLinks_; ++i)
    {
        P[i + 1] =
            P[i]
          + lengths_[i]*vector2D(std::cos(theta[i]), std::sin(theta[i]));
    }
    return P;
}


Foam::scalar Foam::sliderLinkChain::area(const scalar alpha) const
{
    const List<vector2D> P = joints(alpha);

    // Trapezoids between consecutive joints and the h axis
    scalar A = 0;
    for (label i = 0; i < nLinks_; ++i)
    {
        A += 0.5*(P[i].y() + P[i + 1].y())*(P[i + 1].x() - P[i].x());
    }
    return A;
}


// ************************************************************************* //
