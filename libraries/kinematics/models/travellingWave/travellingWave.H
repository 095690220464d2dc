/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::swimmerKinematicsModels::travellingWave

Description
    Undulation of a body midline by a wave travelling from head to tail
    (carangiform, anguilliform, robotic fish):

        h(xi, t) = r L a(x) sin(k x - omega t),   x = xi/L,  k = 2 pi L/lambda

    xi is measured from the snout (the body-frame origin) along the
    longitudinal axis; h is the lateral displacement of the midline along
    eta; zeta is never displaced. The envelope a(x) is any OpenFOAM
    Function1 of x (polynomial, table, csv, coded, ...). The wave crest
    moves towards the tail at c = f lambda.

    Head correction (robotic-fish model): the linear part a1 x of the
    envelope, a1 = a'(0), makes the head swing (yaw) with the slope
    dh/dxi = r a1 sin(-omega t). The correction subtracts that term at the
    head's phase,

        h_c = h - r L a1 x sin(k 0 - omega t) = h + r L a1 x sin(omega t),

    so that the midline slope at the head vanishes when the envelope is
    linear near the head (h_c replaces h in either mapping). The spec
    writes the term as h - L a1 xi sin(omega t), in the paper's phase
    convention sin(k x + omega t); ours, sin(k x - omega t), is the same
    motion with t -> -t, hence the sign. a1 is taken by a one-sided
    second-order difference of the envelope (exact for quadratics).

    Midline-to-body mapping:
      - lateralShift: every cross-section moves along eta by h(xi, t).
        Ahead of the snout (x < 0) and behind the tail (x > 1) the envelope
        argument and the phase are clamped to [0, 1], so those points move
        rigidly with the snout / tail section and the motion is continuous.
      - inextensible: the midline keeps its length. The deformed midline is
        the curve (xi', h(xi', t)); the body point at undeformed xi sits at
        arc length s = xi from the head (head anchored at xi' = 0, with its
        lateral displacement h(0, t)). A point at lateral offset eta keeps
        its distance eta along the curve normal (the section rotates with
        the local slope). Ahead of the head and behind the tail, points
        follow the end tangent. The curve is tabulated on 4000 intervals
        once per (t, r) and cached (arc length by Simpson's rule, values by
        cubic Hermite interpolation); the velocity is analytic: at fixed s,
        dxi'/dt = -int_0^xi' p p_t/sqrt(1 + p^2) dxi''/sqrt(1 + p(xi')^2),
        p = dh/dxi.

    Envelope derivatives are taken by finite differences of the Function1
    within [0, 1] (one-sided at the ends, so tables are not differentiated
    across their clamped bounds). The ramp r scales the amplitude, so the
    inextensible midline keeps its length during the start-up too.

    The frequency is either given or, for tethered Strouhal studies, derived
    from St = f A/U with the tail excursion A = 2 L |a(1)|.

Usage
    \verbatim
    type            travellingWave;
    length          0.3;            // L [m] > 0
    wavelength      0.285;          // lambda [m] > 0
    envelope        polynomial ((0.02 0) (-0.08 1) (0.16 2)); // a(x): Function1
    frequency       2;              // f [Hz] > 0; or instead:
    // strouhal     0.3;            //   St > 0 with
    // speed        0.5;            //   U [m/s] > 0:  f = St U/(2 L |a(1)|)
    mapping         lateralShift;   // lateralShift | inextensible; default
                                    // lateralShift
    headCorrection  false;          // default false
    monitorPoints   { tailTip (0.3 0 0); }
    \endverbatim

SourceFiles
    travellingWave.C

\*---------------------------------------------------------------------------*/

#ifndef swimmerKinematicsModels_travellingWave_H
#define swimmerKinematicsModels_travellingWave_H

#include "swimmerKinematics.H"
#include "Function1.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace swimmerKinematicsModels
{

class travellingWave
:
    public swimmerKinematics
{
public:

    enum class mapping { lateralShift, inextensible };

    static const Enum<mapping> mappingNames;


private:

    //- Time phase of the wave: omega t and its sine and cosine
    struct wavePhase
    {
        scalar omegaT, sinOmegaT, cosOmegaT;
    };

    //- Unit-amplitude lateral offset G (h = r L G) and its rate at one x
    struct unitOffset
    {
        scalar G, Gt;
    };

    //- Unit-amplitude slope P = dG/dx (p = dh/dxi = r P), its rate and its
    //  x-derivative (x = xi/L) and that one's rate at one x
    struct unitSlope
    {
        scalar P, Pt, Px, Pxt;
    };

    //- The inextensible midline at the nodes xi'_j = j L/N for one (t, r,
    //  rDot): arc length s, rate integral I = int_0^xi' p p_t/sigma, and
    //  h, p = dh/dxi and their rates and xi-derivatives
    struct midlineTable
    {
        bool valid = false;
        scalar t = 0;
        scalar r = 0;
        scalar rDot = 0;
        scalarList s, I, q, invSigma;
        scalarList h, ht, p, pt, pXi, ptXi;
    };


    // Private data

        //- Intervals of the inextensible midline table
        static constexpr label nIntervals_ = 4000;

        //- Body length L [m]
        scalar length_;

        //- Wavelength lambda [m]
        scalar wavelength_;

        //- Envelope a(x), x = xi/L
        autoPtr<Function1<scalar>> envelope_;

        mapping mapping_;

        //- Envelope slope a1 removed by the head correction (0 without)
        scalar headSlope_;

        //- Wave number per unit x: k = 2 pi L/lambda
        scalar k_;

        //- Envelope a, a', a'' on the half-step grid x = i/(2N)
        //  (inextensible mapping only: time-independent)
        scalarList aGrid_, aXGrid_, aXXGrid_;

        mutable midlineTable table_;

        //- Envelope at the clamped x of the points of the last lateralShift
        //  call: the motion solver passes the same reference points every
        //  step, and a Function1 evaluation costs more than the rest
        mutable scalarField cachedX_;
        mutable scalarField cachedEnvelope_;


    // Private Member Functions

        //- f given or derived from 'strouhal' and 'speed'
        static scalar readFrequency(const dictionary& dict);

        //- The envelope at the clamped x = xi/L of the points (cached)
        const scalarField& envelopeAt(const pointField& Xl) const;

        //- da/dx by central differences inside [0, 1], one-sided at its ends
        scalar envelopeSlope(const scalar x) const;

        //- d2a/dx2, likewise
        scalar envelopeCurvature(const scalar x) const;

        wavePhase phaseAt(const scalar t) const;

        //- Offset at x with envelope value a
        unitOffset offset
        (
            const scalar x,
            const scalar a,
            const wavePhase& phase
        ) const;

        //- Slope at x with envelope values a, a', a''
        unitSlope slope
        (
            const scalar x,
            const scalar a,
            const scalar aX,
            const scalar aXX,
            const wavePhase& phase
        ) const;

        //- Tabulate the envelope and size the midline table (inextensible)
        void initMidlineTable();

        //- Rebuild the midline table unless it holds (t, r, rDot)
        void updateTable
        (
            const scalar t,
            const scalar r,
            const scalar rDot
        ) const;

        void deformLateralShift
        (
            const pointField& Xl,
            const scalar t,
            const scalar r,
            const scalar rDot,
            vectorField& d,
            vectorField& v
        ) const;

        void deformInextensible
        (
            const pointField& Xl,
            const scalar t,
            const scalar r,
            const scalar rDot,
            vectorField& d,
            vectorField& v
        ) const;


protected:

        virtual void deform
        (
            const pointField& Xl,
            const scalar t,
            const scalar r,
            const scalar rDot,
            vectorField& d,
            vectorField& v
        ) const;


public:

    //- Runtime type information
    TypeName("travellingWave");


    // Constructors

        explicit travellingWave(const dictionary& dict);


    // Member Functions

        //- Body length L [m]
        virtual scalar length() const
        {
            return length_;
        }

        //- Wavelength lambda [m]
        scalar wavelength() const
        {
            return wavelength_;
        }

        //- Wave speed c = f lambda [m/s]
        virtual scalar waveSpeed() const
        {
            return frequency()*wavelength_;
        }

        //- Tail amplitude L |a(1)| [m] (half the tail excursion)
        scalar tailAmplitude() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace swimmerKinematicsModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
