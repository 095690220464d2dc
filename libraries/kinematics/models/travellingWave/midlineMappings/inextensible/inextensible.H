/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::midlineMappings::inextensible

Description
    The midline keeps its length (doc/kinematics.md). The deformed midline
    is the curve (xi', h(xi', t)) of an inextensibleMidline; the body point
    at undeformed xi sits at arc length s = xi from the head (head anchored
    at xi' = 0, with its lateral displacement h(0, t)). A point at lateral
    offset eta keeps its distance eta along the curve normal (the section
    rotates with the local slope). Ahead of the head and behind the tail,
    points follow the end tangent. The ramp scales the amplitude, so the
    midline keeps its length during the start-up too.

    The velocity is analytic: at fixed s,
        dxi'/dt = -I(xi')/sqrt(1 + p(xi')^2),
    I the midline's rate integral, p = dh/dxi.

Usage
    \verbatim
    mapping         inextensible;
    \endverbatim

SourceFiles
    inextensible.C

\*---------------------------------------------------------------------------*/

#ifndef midlineMappings_inextensible_H
#define midlineMappings_inextensible_H

#include "midlineMapping.H"
#include "inextensibleMidline.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace midlineMappings
{

class inextensible
:
    public midlineMapping
{
    // Private data

        //- The midline of the last (t, r, rDot)
        mutable inextensibleMidline midline_;


public:

    //- Runtime type information
    TypeName("inextensible");


    // Constructors

        explicit inextensible(const undulationWave& wave);


    // Member Functions

        //- Each point keeps its arc length and normal offset
        virtual void deform
        (
            const pointField& Xl, const scalar t, const scalar r,
            const scalar rDot, vectorField& d, vectorField& v
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace midlineMappings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
