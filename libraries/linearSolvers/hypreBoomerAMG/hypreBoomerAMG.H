/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::hypreBoomerAMG

Description
    lduMatrix preconditioner: V-cycles of hypre's algebraic multigrid
    BoomerAMG (Debian libhypre-dev), for the pressure equation on v1912's
    overset meshes, whose matrices (acceptor rows with their donor weights,
    not symmetric) OpenFOAM's GAMG agglomerates poorly.

    It preconditions one of OpenFOAM's Krylov solvers (PBiCGStab for
    overset matrices, PCG for symmetric ones): the solver applies the whole
    operator (every interface included) and decides convergence as usual,
    so the solution is the solver's to its tolerance whatever the
    preconditioner; BoomerAMG only makes the iterations few. The AMG set-up
    (hypreAMGHierarchy) is kept per field and reused while the matrix is
    unchanged (the correctors of one outer corrector) or, with setupReuse
    timeStep, for the whole time step.

    On several ranks one AMG over all of them (parallel global, the
    default: the processor patches and the overset remote donors are
    off-rank columns of one hypre matrix), or a block-Jacobi of each rank's
    own rows (parallel blockJacobi); hypreAMGHierarchy.

Usage
    system/controlDict: libs (swimLinearSolvers);
    system/fvSolution:
    \verbatim
    p
    {
        solver          PBiCGStab;
        preconditioner
        {
            preconditioner  hypreBoomerAMG;
            // optional, defaults: hypreAMGHierarchy's controls
            strongThreshold 0.5;
            setupReuse      matrix;
            parallel        global;
        }
        tolerance       1e-6;
        relTol          0.05;
    }
    \endverbatim
    (or "preconditioner hypreBoomerAMG;" for the defaults)

SourceFiles
    hypreBoomerAMG.C

\*---------------------------------------------------------------------------*/

#ifndef hypreBoomerAMG_H
#define hypreBoomerAMG_H

#include "lduMatrix.H"
#include "hypreAMGHierarchy.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class hypreBoomerAMG Declaration
\*---------------------------------------------------------------------------*/

class hypreBoomerAMG
:
    public lduMatrix::preconditioner
{
    // Private Data

        //- The set-up of the solver's field (owned by the mesh's registry)
        const hypreAMGHierarchy& hierarchy_;


public:

    //- Runtime type information
    TypeName("hypreBoomerAMG");


    // Constructors

        //- Construct for the solver's matrix with the preconditioner's
        //- controls
        hypreBoomerAMG
        (
            const lduMatrix::solver& sol,
            const dictionary& controls
        );


    //- Destructor
    virtual ~hypreBoomerAMG() = default;


    // Member Functions

        //- wA: BoomerAMG's approximation of A^-1 rA
        virtual void precondition
        (
            solveScalarField& wA,
            const solveScalarField& rA,
            const direction cmpt = 0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
