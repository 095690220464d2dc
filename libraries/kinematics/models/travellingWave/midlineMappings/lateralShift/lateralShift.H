/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::midlineMappings::lateralShift

Description
    Every cross-section of the body moves along eta by the midline's
    h(xi, t) (doc/kinematics.md). Ahead of the snout (x < 0) and behind the
    tail (x > 1) the envelope argument and the phase are clamped to [0, 1],
    so those points move rigidly with the snout or tail section and the
    motion is continuous.

    The envelope at the points of the last call is kept: the motion solver
    passes the same reference points every step, and a Function1 evaluation
    costs more than the rest.

Usage
    \verbatim
    mapping         lateralShift;
    \endverbatim

SourceFiles
    lateralShift.C

\*---------------------------------------------------------------------------*/

#ifndef midlineMappings_lateralShift_H
#define midlineMappings_lateralShift_H

#include "midlineMapping.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace midlineMappings
{

class lateralShift
:
    public midlineMapping
{
    // Private data

        //- The points' xi of the last call and the envelope at their
        //  clamped x = xi/L
        mutable scalarField cachedXi_;
        mutable scalarField cachedEnvelope_;


    // Private Member Functions

        //- The envelope at the clamped x = xi/L of the points (cached)
        const scalarField& envelopeAt(const pointField& Xl) const;


public:

    //- Runtime type information
    TypeName("lateralShift");


    // Constructors

        explicit lateralShift(const undulationWave& wave);


    // Member Functions

        //- Each point moves along eta with its (clamped) section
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
