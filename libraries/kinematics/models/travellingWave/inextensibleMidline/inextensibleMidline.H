/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::inextensibleMidline

Description
    The deformed midline (xi', h(xi', t)) of an undulationWave that keeps
    its length, tabulated at the nodes xi'_j = j L/N (N = 4000) for one
    (t, r, rDot), r the ramp: arc length s from the head (Simpson's rule
    with the interval midpoints), h, the slope p = dh/dxi, their rates and
    xi-derivatives, and the rate integral I = int_0^xi' p p_t/sigma dxi'',
    sigma = sqrt(1 + p^2) (doc/kinematics.md).

    at(s) interpolates the table by cubic Hermite polynomials: the deformed
    position xi'(s) of the section at arc length s (from the inverse's
    derivative 1/sigma), then h, p and their rates there. The envelope and
    its derivatives are tabulated once on the half-step grid.

SourceFiles
    inextensibleMidline.C

\*---------------------------------------------------------------------------*/

#ifndef inextensibleMidline_H
#define inextensibleMidline_H

#include "undulationWave.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class inextensibleMidline
{
public:

    //- The midline at the section of arc length s
    struct section
    {
        //- Deformed position xi' along the body axis
        scalar xi;

        //- Lateral position h, its rate, the slope p = dh/dxi, its
        //  xi-derivative and its rate at fixed xi'
        scalar h, ht, p, pXi, pt;

        //- Rate integral I(xi')
        scalar I;
    };


private:

    // Private data

        //- Intervals of the table
        static constexpr label nIntervals_ = 4000;

        const undulationWave& wave_;

        //- Envelope a, a', a'' on the half-step grid x = i/(2N)
        scalarList aGrid_, aXGrid_, aXXGrid_;

        //- The (t, r, rDot) tabulated; valid_ false before the first
        bool valid_;
        scalar t_, r_, rDot_;

        //- The table at the nodes
        scalarList s_, I_, q_, invSigma_;
        scalarList h_, ht_, p_, pt_, pXi_, ptXi_;


public:

    // Constructors

        //- Tabulate the envelope of the wave (kept by reference)
        explicit inextensibleMidline(const undulationWave& wave);


    // Member Functions

        //- Rebuild the table unless it holds (t, r, rDot)
        void update(const scalar t, const scalar r, const scalar rDot);

        //- The midline at arc length s in [0, L] of the table
        section at(const scalar s) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
