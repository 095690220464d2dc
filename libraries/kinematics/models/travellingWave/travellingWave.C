/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "travellingWave.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace swimmerKinematicsModels
{
    defineTypeNameAndDebug(travellingWave, 0);
    addToRunTimeSelectionTable(swimmerKinematics, travellingWave, dictionary);
}
}


const Foam::Enum<Foam::swimmerKinematicsModels::travellingWave::mapping>
Foam::swimmerKinematicsModels::travellingWave::mappingNames
({
    {mapping::lateralShift, "lateralShift"},
    {mapping::inextensible, "inextensible"},
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;

//- Finite-difference steps of the envelope's first and second derivatives
//  (balance truncation and round-off for an O(1) envelope)
const scalar slopeStep = 1e-5;
const scalar curvatureStep = 1e-4;

//- Cubic Hermite basis at u in [0, 1] and its u-derivative: interpolates
//  a function from its values and derivatives at both ends of an interval
struct hermite
{
    scalar h00, h10, h01, h11;
    scalar d00, d10, d01, d11;

    explicit hermite(const scalar u)
    :
        h00((2*u - 3)*u*u + 1),
        h10(((u - 2)*u + 1)*u),
        h01((3 - 2*u)*u*u),
        h11((u - 1)*u*u),
        d00(6*u*(u - 1)),
        d10((3*u - 4)*u + 1),
        d01(6*u*(1 - u)),
        d11((3*u - 2)*u)
    {}

    //- Value from f0, f1 and the derivatives f0x, f1x over an interval dx
    scalar value
    (
        const scalar f0,
        const scalar f0x,
        const scalar f1,
        const scalar f1x,
        const scalar dx
    ) const
    {
        return h00*f0 + h01*f1 + dx*(h10*f0x + h11*f1x);
    }

    //- Derivative of that value
    scalar slope
    (
        const scalar f0,
        const scalar f0x,
        const scalar f1,
        const scalar f1x,
        const scalar dx
    ) const
    {
        return (d00*f0 + d01*f1)/dx + d10*f0x + d11*f1x;
    }
};

}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::swimmerKinematicsModels::travellingWave::readFrequency
(
    const dictionary& dict
)
{
    const bool hasFrequency = kinematicsInput::exactlyOne
    (
        dict, "frequency", "[Hz]", "strouhal", "(with 'speed' [m/s])"
    );

    if (hasFrequency)
    {
        return kinematicsInput::read
        (
            dict, "frequency", kinematicsInput::positive()
        );
    }

    const scalar St =
        kinematicsInput::read(dict, "strouhal", kinematicsInput::positive());
    const scalar U =
        kinematicsInput::read(dict, "speed", kinematicsInput::positive());
    const scalar L =
        kinematicsInput::read(dict, "length", kinematicsInput::positive());
    const autoPtr<Function1<scalar>> envelope
    (
        Function1<scalar>::New("envelope", dict)
    );
    kinematicsInput::checkFinite(*envelope, dict, "envelope", "x", 0, 1);
    const scalar A = 2*L*mag(envelope->value(1));

    if (!(A > 0))
    {
        FatalIOErrorInFunction(dict)
            << "'strouhal' in dictionary " << dict.name() << " needs a tail "
            << "excursion A = 2 L |a(1)| > 0, but 'envelope' is 0 at the tail"
            << exit(FatalIOError);
    }

    return St*U/A;
}


Foam::scalar Foam::swimmerKinematicsModels::travellingWave::envelopeSlope
(
    const scalar x
) const
{
    const Function1<scalar>& a = envelope_();
    const scalar h = slopeStep;

    if (x - h < 0)
    {
        return (-3*a.value(x) + 4*a.value(x + h) - a.value(x + 2*h))/(2*h);
    }
    if (x + h > 1)
    {
        return (3*a.value(x) - 4*a.value(x - h) + a.value(x - 2*h))/(2*h);
    }
    return (a.value(x + h) - a.value(x - h))/(2*h);
}


Foam::scalar Foam::swimmerKinematicsModels::travellingWave::envelopeCurvature
(
    const scalar x
) const
{
    const Function1<scalar>& a = envelope_();
    const scalar h = curvatureStep;

    if (x - h < 0)
    {
        return
            (
                2*a.value(x) - 5*a.value(x + h)
              + 4*a.value(x + 2*h) - a.value(x + 3*h)
            )/sqr(h);
    }
    if (x + h > 1)
    {
        return
            (
                2*a.value(x) - 5*a.value(x - h)
              + 4*a.value(x - 2*h) - a.value(x - 3*h)
            )/sqr(h);
    }
    return (a.value(x + h) - 2*a.value(x) + a.value(x - h))/sqr(h);
}


Foam::swimmerKinematicsModels::travellingWave::wavePhase
Foam::swimmerKinematicsModels::travellingWave::phaseAt(const scalar t) const
{
    const scalar omegaT = omega()*t;
    return {omegaT, sin(omegaT), cos(omegaT)};
}


Foam::swimmerKinematicsModels::travellingWave::unitOffset
Foam::swimmerKinematicsModels::travellingWave::offset
(
    const scalar x,
    const scalar a,
    const wavePhase& phase
) const
{
    const scalar w = omega();
    const scalar phi = k_*x - phase.omegaT;
    const scalar c = headSlope_*x;

    return
    {
        a*sin(phi) + c*phase.sinOmegaT,
        w*(-a*cos(phi) + c*phase.cosOmegaT)
    };
}


Foam::swimmerKinematicsModels::travellingWave::unitSlope
Foam::swimmerKinematicsModels::travellingWave::slope
(
    const scalar x,
    const scalar a,
    const scalar aX,
    const scalar aXX,
    const wavePhase& phase
) const
{
    const scalar w = omega();
    const scalar phi = k_*x - phase.omegaT;
    const scalar sinPhi = sin(phi);
    const scalar cosPhi = cos(phi);
    const scalar k = k_;

    return
    {
        aX*sinPhi + a*k*cosPhi + headSlope_*phase.sinOmegaT,
        w*(-aX*cosPhi + a*k*sinPhi + headSlope_*phase.cosOmegaT),
        aXX*sinPhi + 2*aX*k*cosPhi - a*k*k*sinPhi,
        w*(-aXX*cosPhi + 2*aX*k*sinPhi + a*k*k*cosPhi)
    };
}


void Foam::swimmerKinematicsModels::travellingWave::initMidlineTable()
{
    const label n = 2*nIntervals_ + 1;
    aGrid_.setSize(n);
    aXGrid_.setSize(n);
    aXXGrid_.setSize(n);

    for (label i = 0; i < n; ++i)
    {
        const scalar x = scalar(i)/(n - 1);
        aGrid_[i] = envelope_->value(x);
        aXGrid_[i] = envelopeSlope(x);
        aXXGrid_[i] = envelopeCurvature(x);
    }

    const label nNodes = nIntervals_ + 1;
    for
    (
        scalarList* f :
        {
            &table_.s, &table_.I, &table_.q, &table_.invSigma,
            &table_.h, &table_.ht, &table_.p, &table_.pt,
            &table_.pXi, &table_.ptXi
        }
    )
    {
        f->setSize(nNodes);
    }
}


void Foam::swimmerKinematicsModels::travellingWave::updateTable
(
    const scalar t,
    const scalar r,
    const scalar rDot
) const
{
    midlineTable& tb = table_;
    if (tb.valid && tb.t == t && tb.r == r && tb.rDot == rDot)
    {
        return;
    }

    const label N = nIntervals_;
    const scalar dXi = length_/N;
    const wavePhase phase = phaseAt(t);

    // Slope and its rate at half-grid node i (x = i/2N)
    auto slopeAt = [&](const label i, scalar& p, scalar& pt)
    {
        const unitSlope S =
            slope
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
        const unitOffset O = offset(scalar(j)/N, aGrid_[i], phase);
        const unitSlope S = slopeAt(i, tb.p[j], tb.pt[j]);

        tb.h[j] = r*length_*O.G;
        tb.ht[j] = length_*(rDot*O.G + r*O.Gt);
        tb.pXi[j] = r*S.Px/length_;
        tb.ptXi[j] = (rDot*S.Px + r*S.Pxt)/length_;

        const scalar sigma = sqrt(1 + sqr(tb.p[j]));
        tb.invSigma[j] = 1/sigma;
        tb.q[j] = tb.p[j]*tb.pt[j]/sigma;

        if (j == 0)
        {
            tb.s[0] = 0;
            tb.I[0] = 0;
            continue;
        }

        // Simpson's rule over [xi_j-1, xi_j] with its midpoint
        scalar pMid, ptMid;
        slopeAt(i - 1, pMid, ptMid);
        const scalar sigmaMid = sqrt(1 + sqr(pMid));

        tb.s[j] =
            tb.s[j-1]
          + dXi/6*(1/tb.invSigma[j-1] + 4*sigmaMid + sigma);
        tb.I[j] =
            tb.I[j-1]
          + dXi/6*(tb.q[j-1] + 4*pMid*ptMid/sigmaMid + tb.q[j]);
    }

    tb.t = t;
    tb.r = r;
    tb.rDot = rDot;
    tb.valid = true;
}


const Foam::scalarField&
Foam::swimmerKinematicsModels::travellingWave::envelopeAt
(
    const pointField& Xl
) const
{
    bool same = (cachedX_.size() == Xl.size());
    for (label i = 0; same && i < Xl.size(); ++i)
    {
        same = (cachedX_[i] == Xl[i].x());
    }
    if (!same)
    {
        cachedX_.resize(Xl.size());
        cachedEnvelope_.resize(Xl.size());
        forAll(Xl, i)
        {
            cachedX_[i] = Xl[i].x();
            const scalar x = min(max(Xl[i].x()/length_, scalar(0)), scalar(1));
            cachedEnvelope_[i] = envelope_->value(x);
        }
    }
    return cachedEnvelope_;
}


void Foam::swimmerKinematicsModels::travellingWave::deformLateralShift
(
    const pointField& Xl,
    const scalar t,
    const scalar r,
    const scalar rDot,
    vectorField& d,
    vectorField& v
) const
{
    const wavePhase phase = phaseAt(t);
    const scalarField& a = envelopeAt(Xl);

    forAll(Xl, i)
    {
        // Clamped: rigid, continuous motion ahead of the snout and aft
        const scalar x = min(max(Xl[i].x()/length_, scalar(0)), scalar(1));
        const unitOffset O = offset(x, a[i], phase);

        d[i] = vector(0, r*length_*O.G, 0);
        v[i] = vector(0, length_*(rDot*O.G + r*O.Gt), 0);
    }
}


void Foam::swimmerKinematicsModels::travellingWave::deformInextensible
(
    const pointField& Xl,
    const scalar t,
    const scalar r,
    const scalar rDot,
    vectorField& d,
    vectorField& v
) const
{
    updateTable(t, r, rDot);
    const midlineTable& tb = table_;
    const label N = nIntervals_;
    const scalar dXi = length_/N;

    forAll(Xl, i)
    {
        const scalar xi = Xl[i].x();
        const scalar eta = Xl[i].y();

        // Arc length of the point's section; beyond the ends the point
        // follows the end tangent by the remaining distance e
        const scalar s = min(max(xi, scalar(0)), length_);
        const scalar e = xi - s;

        // Interval of s and deformed position xi' there: cubic Hermite of
        // the inverse xi'(s), whose derivative is 1/sigma
        const label j =
            min
            (
                max
                (
                    label(std::upper_bound(tb.s.cbegin(), tb.s.cend(), s)
                  - tb.s.cbegin()) - 1,
                    label(0)
                ),
                N - 1
            );
        const scalar ds = tb.s[j+1] - tb.s[j];
        const scalar xiP =
            hermite((s - tb.s[j])/ds).value
            (
                j*dXi, tb.invSigma[j], (j + 1)*dXi, tb.invSigma[j+1], ds
            );

        const hermite H((xiP - j*dXi)/dXi);
        const scalar h = H.value(tb.h[j], tb.p[j], tb.h[j+1], tb.p[j+1], dXi);
        const scalar ht =
            H.value(tb.ht[j], tb.pt[j], tb.ht[j+1], tb.pt[j+1], dXi);
        const scalar p =
            H.value(tb.p[j], tb.pXi[j], tb.p[j+1], tb.pXi[j+1], dXi);
        const scalar pXi =
            H.slope(tb.p[j], tb.pXi[j], tb.p[j+1], tb.pXi[j+1], dXi);
        const scalar pt =
            H.value(tb.pt[j], tb.ptXi[j], tb.pt[j+1], tb.ptXi[j+1], dXi);
        const scalar I = H.value(tb.I[j], tb.q[j], tb.I[j+1], tb.q[j+1], dXi);

        const scalar invSigma = 1/sqrt(1 + sqr(p));

        // The section's arc length is fixed: xi' moves, the slope follows
        const scalar xiPDot = -I*invSigma;
        const scalar pDot = pt + pXi*xiPDot;
        const scalar turnRate = pDot*pow3(invSigma);

        // Position: midline + e tangent (1, p)/sigma + eta normal (-p, 1)/sigma
        d[i] = vector
        (
            xiP + (e - eta*p)*invSigma - xi,
            h + (e*p + eta)*invSigma - eta,
            0
        );
        v[i] = vector
        (
            xiPDot - turnRate*(e*p + eta),
            ht + p*xiPDot + turnRate*(e - eta*p),
            0
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimmerKinematicsModels::travellingWave::travellingWave
(
    const dictionary& dict
)
:
    swimmerKinematics(dict, readFrequency(dict)),
    length_(kinematicsInput::read(dict, "length", kinematicsInput::positive())),
    wavelength_
    (
        kinematicsInput::read(dict, "wavelength", kinematicsInput::positive())
    ),
    envelope_(Function1<scalar>::New("envelope", dict)),
    mapping_
    (
        kinematicsInput::readEnumOrDefault
        (
            mappingNames, dict, "mapping", mapping::lateralShift
        )
    ),
    headSlope_(0),
    k_(constant::mathematical::twoPi*length_/wavelength_)
{
    // Over the body, x in [0, 1], before anything evaluates the envelope
    kinematicsInput::checkFinite(envelope_(), dict, "envelope", "x", 0, 1);

    if (dict.getOrDefault<bool>("headCorrection", false))
    {
        headSlope_ = envelopeSlope(0);
    }

    if (mapping_ == mapping::inextensible)
    {
        initMidlineTable();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::swimmerKinematicsModels::travellingWave::tailAmplitude()
const
{
    return length_*mag(envelope_->value(1));
}


void Foam::swimmerKinematicsModels::travellingWave::deform
(
    const pointField& Xl,
    const scalar t,
    const scalar r,
    const scalar rDot,
    vectorField& d,
    vectorField& v
) const
{
    if (mapping_ == mapping::inextensible)
    {
        deformInextensible(Xl, t, r, rDot, d, v);
    }
    else
    {
        deformLateralShift(Xl, t, r, rDot, d, v);
    }
}


// ************************************************************************* //
