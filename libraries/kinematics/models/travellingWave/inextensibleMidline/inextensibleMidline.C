/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "inextensibleMidline.H"
#include "cubicHermite.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::inextensibleMidline::inextensibleMidline(const undulationWave& wave)
:
    wave_(wave),
    aGrid_(2*nIntervals_ + 1),
    aXGrid_(aGrid_.size()),
    aXXGrid_(aGrid_.size()),
    valid_(false),
    t_(0),
    r_(0),
    rDot_(0)
{
    const label n = aGrid_.size();
    for (label i = 0; i < n; ++i)
    {
        const scalar x = scalar(i)/(n - 1);
        aGrid_[i] = wave_.envelope(x);
        aXGrid_[i] = wave_.envelopeSlope(x);
        aXXGrid_[i] = wave_.envelopeCurvature(x);
    }

    for
    (
        scalarList* f :
        {&s_, &I_, &q_, &invSigma_, &h_, &ht_, &p_, &pt_, &pXi_, &ptXi_}
    )
    {
        f->setSize(nIntervals_ + 1);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::inextensibleMidline::update
(
    const scalar t,
    const scalar r,
    const scalar rDot
)
{
    if (valid_ && t_ == t && r_ == r && rDot_ == rDot)
    {
        return;
    }

    const label N = nIntervals_;
    const scalar L = wave_.length();
    const scalar dXi = L/N;
    const undulationWave::phase phase = wave_.phaseAt(t);

    // Slope and its rate at half-grid node i (x = i/2N)
    auto slopeAt = [&](const label i, scalar& p, scalar& pt)
    {
        const undulationWave::slope S =
            wave_.slopeAt
            (
                scalar(i)/(2*N), aGrid_[i], aXGrid_[i], aXXGrid_[i], phase
            );
        p = r*S.P;
        pt = rDot*S.P + r*S.Pt;
        return S;
    };

    for (label j = 0; j <= N; ++j)
    {
        const label i = 2*j;
        const undulationWave::offset O =
            wave_.offsetAt(scalar(j)/N, aGrid_[i], phase);
        const undulationWave::slope S = slopeAt(i, p_[j], pt_[j]);

        h_[j] = r*L*O.G;
        ht_[j] = L*(rDot*O.G + r*O.Gt);
        pXi_[j] = r*S.Px/L;
        ptXi_[j] = (rDot*S.Px + r*S.Pxt)/L;

        const scalar sigma = sqrt(1 + sqr(p_[j]));
        invSigma_[j] = 1/sigma;
        q_[j] = p_[j]*pt_[j]/sigma;

        if (j == 0)
        {
            s_[0] = 0;
            I_[0] = 0;
            continue;
        }

        // Simpson's rule over [xi_j-1, xi_j] with its midpoint
        scalar pMid, ptMid;
        slopeAt(i - 1, pMid, ptMid);
        const scalar sigmaMid = sqrt(1 + sqr(pMid));

        s_[j] = s_[j-1] + dXi/6*(1/invSigma_[j-1] + 4*sigmaMid + sigma);
        I_[j] = I_[j-1] + dXi/6*(q_[j-1] + 4*pMid*ptMid/sigmaMid + q_[j]);
    }

    t_ = t;
    r_ = r;
    rDot_ = rDot;
    valid_ = true;
}


Foam::inextensibleMidline::section Foam::inextensibleMidline::at
(
    const scalar s
) const
{
    const label N = nIntervals_;
    const scalar dXi = wave_.length()/N;

    // Interval of s and deformed position xi' there: cubic Hermite of the
    // inverse xi'(s), whose derivative is 1/sigma
    const label j =
        min
        (
            max
            (
                label(std::upper_bound(s_.cbegin(), s_.cend(), s)
              - s_.cbegin()) - 1,
                label(0)
            ),
            N - 1
        );
    const scalar ds = s_[j+1] - s_[j];
    const scalar xiP =
        cubicHermite((s - s_[j])/ds).value
        (
            {j*dXi, invSigma_[j], (j + 1)*dXi, invSigma_[j+1]}, ds
        );

    // Values and xi-derivatives at both ends of interval j
    auto ends = [j](const scalarList& f, const scalarList& fXi)
    {
        return cubicHermite::ends{f[j], fXi[j], f[j+1], fXi[j+1]};
    };

    const cubicHermite H((xiP - j*dXi)/dXi);
    return
    {
        xiP,
        H.value(ends(h_, p_), dXi),
        H.value(ends(ht_, pt_), dXi),
        H.value(ends(p_, pXi_), dXi),
        H.slope(ends(p_, pXi_), dXi),
        H.value(ends(pt_, ptXi_), dXi),
        H.value(ends(I_, q_), dXi)
    };
}


// ************************************************************************* //
