/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "finSection.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::finSection::finSection
(
    const swimmerKinematics& kinematics,
    const scalar xi,
    const label side,
    const scalar rootOffset,
    const scalar span,
    const label nTimes,
    const label nSpan
)
:
    times_(nTimes),
    shapes_(nTimes),
    areas_(nTimes),
    tipAmplitude_(0),
    tipPhase_(0)
{
    if (nTimes < 4 || nSpan < 2 || !(span > 0) || (side != 1 && side != -1))
    {
        FatalErrorInFunction
            << "Need at least 4 times and 2 span samples, span > 0 and side"
            << " +-1; got " << nTimes << ", " << nSpan << ", " << span
            << ", " << side << exit(FatalError);
    }

    const bodyFrame& frame = kinematics.frame();
    const tensor& R = frame.rotation();

    // Undeformed section points, global
    pointField X(nSpan);
    forAll(X, j)
    {
        const scalar eta = side*(rootOffset + span*j/(nSpan - 1));
        X[j] = frame.origin() + (R & vector(xi, eta, 0));
    }

    const scalar T = kinematics.period();

    forAll(times_, k)
    {
        times_[k] = k*T/nTimes;
        const vectorField d(kinematics.displacement(X, times_[k]));

        List<vector2D>& P = shapes_[k];
        P.setSize(nSpan);
        forAll(P, j)
        {
            const vector local = R.T() & (X[j] + d[j] - frame.origin());
            P[j] = vector2D(side*local.y() - rootOffset, local.z())/span;
        }
    }

    analyse(kinematics.omega());
}


Foam::finSection::finSection
(
    const List<List<vector2D>>& shapes,
    const scalar omega
)
:
    times_(shapes.size()),
    shapes_(shapes),
    areas_(shapes.size()),
    tipAmplitude_(0),
    tipPhase_(0)
{
    if (shapes.size() < 4 || !(omega > 0))
    {
        FatalErrorInFunction
            << "Need at least 4 shapes and omega > 0; got " << shapes.size()
            << ", " << omega << exit(FatalError);
    }
    forAll(times_, k)
    {
        times_[k] = k*constant::mathematical::twoPi/(omega*shapes.size());
    }
    analyse(omega);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::finSection::analyse(const scalar omega)
{
    scalar sinSum = 0;
    scalar cosSum = 0;
    forAll(shapes_, k)
    {
        areas_[k] = polylineArea(shapes_[k]);

        const scalar vTip = shapes_[k].last().y();
        sinSum += vTip*std::sin(omega*times_[k]);
        cosSum += vTip*std::cos(omega*times_[k]);
    }

    // Discrete Fourier sums over a whole period are exact for the first
    // harmonic
    tipAmplitude_ = 2*std::hypot(sinSum, cosSum)/shapes_.size();
    tipPhase_ = std::atan2(cosSum, sinSum);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::finSection::arcArea(const scalar kappa, const scalar hMax)
{
    const scalar u = kappa*hMax;

    // 1 - sqrt(1 - u^2) = u^2/2 + u^4/8 + u^6/16 + 5 u^8/128 + ...,
    // integrated term by term; the closed form loses digits there
    if (std::abs(u) < 1e-2)
    {
        const scalar h3 = hMax*hMax*hMax;
        const scalar u2 = u*u;
        return kappa*h3*(1.0/6 + u2*(1.0/40 + u2*(1.0/112 + u2*5.0/1152)));
    }

    const scalar k = std::abs(kappa);
    const scalar A =
        hMax/k
      - 0.5*(hMax*std::sqrt(1/(k*k) - hMax*hMax) + std::asin(k*hMax)/(k*k));
    return kappa > 0 ? A : -A;
}


Foam::scalar Foam::finSection::polylineArea(const UList<vector2D>& P)
{
    scalar A = 0;
    for (label j = 1; j < P.size(); ++j)
    {
        A += 0.5*(P[j - 1].y() + P[j].y())*(P[j].x() - P[j - 1].x());
    }
    return A;
}


Foam::scalar Foam::finSection::heightAt
(
    const UList<vector2D>& P,
    const scalar h
)
{
    if (h <= P.first().x())
    {
        return P.first().y();
    }
    for (label j = 1; j < P.size(); ++j)
    {
        if (h <= P[j].x())
        {
            const scalar w = (h - P[j - 1].x())/(P[j].x() - P[j - 1].x());
            return (1 - w)*P[j - 1].y() + w*P[j].y();
        }
    }
    return P.last().y();
}


// ************************************************************************* //
