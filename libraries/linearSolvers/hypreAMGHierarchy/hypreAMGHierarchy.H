/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::hypreAMGHierarchy

Description
    hypre's BoomerAMG set-up (the coarse levels and their operators) of one
    lduMatrix, kept in the mesh's registry so that the solves of one field
    reuse it while the matrix allows.

    The matrix is copied into a hypre ParCSR matrix row by row: the
    diagonal, and for every face of the matrix's addressing the upper
    coefficient in the lower cell's row and the lower coefficient in the
    upper cell's row. On an overset mesh the addressing is v1912's extended
    one while the solver runs (dynamicOversetFvMesh's donor-acceptor faces
    are ordinary faces of it), so the copy holds the acceptor rows with
    their donor weights.

    On several ranks (parallel):
      - global: one hypre matrix over all ranks (MPI_COMM_WORLD), its rows
        numbered rank by rank (globalIndex), with the couplings of the
        solver's processor interfaces - the processor patches and v1912's
        remote donors of a decomposed overset mesh - as off-rank columns
        (processorCouplings; two entries of one row and column, a
        processor face and a remote donor to the same cell, are summed):
        one parallel AMG, whose iterations stay close to the serial ones
        (hypre's Gauss-Seidel smoothers are Jacobi across ranks). The
        set-up is collective: every rank rebuilds when any rank's matrix
        needs it;
      - blockJacobi: each rank's hierarchy is of its own rows
        (MPI_COMM_SELF), the interfaces are left out; a block-Jacobi
        preconditioner of local AMG cycles, without communication in the
        AMG, whose iterations grow with the number of ranks.
    Either way the Krylov solver around it applies the whole operator.

    Reuse (setupReuse):
      - matrix: the set-up is rebuilt unless addressing and coefficients are
        those of the last set-up, bit for bit (the p matrices of the PISO
        and non-orthogonal correctors of one outer corrector are; global:
        the couplings' coefficients too, on every rank);
      - timeStep: rebuilt at the first solve of every setupInterval-th time
        step (default every step) or when the cell count changes; the
        solves in between use it with their own matrix (whose coefficients
        and, on a moving overset mesh, acceptor rows differ) - as a
        preconditioner only, so the solution is unchanged, the iterations
        may grow;
      - never: rebuilt for every solve.

    MPI: Debian's hypre is built with MPI. In a serial run, MPI is started
    with the first set-up (UPstream::initNull) and finalized by OpenFOAM at
    exit.

Usage
    Through the hypreBoomerAMG preconditioner; its controls (defaults):
    \verbatim
    strongThreshold   0.5;          // (0, 1): strength of connection
    coarsening        HMIS;         // HMIS, PMIS, Falgout, CLJP
    interpolation     extendedI;    // extendedI, classical, direct
    smoother          symmetricGaussSeidel;
                                    // symmetricGaussSeidel, GaussSeidel,
                                    // l1GaussSeidel, Jacobi
    aggressiveLevels  0;            // >= 0 levels of aggressive coarsening
    maxLevels         25;           // >= 1
    cycles            1;            // >= 1 V-cycles per preconditioning
    setupReuse        matrix;       // matrix, timeStep, never
    setupInterval     1;            // >= 1 time steps (timeStep only)
    parallel          global;       // global, blockJacobi
    \endverbatim

SourceFiles
    hypreAMGHierarchy.C

\*---------------------------------------------------------------------------*/

#ifndef hypreAMGHierarchy_H
#define hypreAMGHierarchy_H

#include "lduMatrix.H"
#include "regIOobject.H"
#include "Enum.H"

// hypre's handles (HYPRE_IJMatrix etc.) are pointers to these
struct hypre_IJMatrix_struct;
struct hypre_IJVector_struct;
struct hypre_Solver_struct;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class hypreAMGHierarchy Declaration
\*---------------------------------------------------------------------------*/

class hypreAMGHierarchy
:
    public regIOobject
{
public:

    //- When the set-up is rebuilt
    enum class reuse { matrix, timeStep, never };

    static const Enum<reuse> reuseNames;

    //- How the ranks of a decomposed run share the AMG
    enum class parallelMode { global, blockJacobi };

    static const Enum<parallelMode> parallelModeNames;


    //- BoomerAMG's controls, read from the preconditioner's dictionary
    struct controls
    {
        scalar strongThreshold = 0.5;
        int coarsenType = 10;
        int interpType = 6;
        int relaxType = 6;
        int aggressiveLevels = 0;
        int maxLevels = 25;
        int cycles = 1;
        reuse setupReuse = reuse::matrix;
        int setupInterval = 1;
        parallelMode parallel = parallelMode::global;

        controls() = default;

        //- Read from dict (defaults where absent); bad values stop with
        //  the dictionary, keyword and accepted values
        explicit controls(const dictionary& dict);

        bool operator==(const controls& c) const;
    };


private:

    // Private Data

        controls controls_;

        //- Rows (cells) of the matrix
        label n_ = 0;

        //- Addressing and coefficients of the last set-up
        labelList lowerAddr_;
        labelList upperAddr_;
        scalarField diag_;
        scalarField lower_;
        scalarField upper_;

        //- Coefficients of the couplings to other ranks of the last set-up
        //  (global only)
        scalarField couplings_;

        //- Time index of the last set-up
        label setupTimeIndex_ = -1;

        //- Set-ups and reuses so far
        label nSetups_ = 0;
        label nReuses_ = 0;

        hypre_IJMatrix_struct* A_ = nullptr;
        hypre_IJVector_struct* b_ = nullptr;
        hypre_IJVector_struct* x_ = nullptr;
        hypre_Solver_struct* amg_ = nullptr;


    // Private Member Functions

        //- Destroy the hypre objects
        void clear();

        //- Whether the matrix is one over all ranks (global, in parallel)
        bool global() const;

        //- Whether the set-up of the last matrix serves this one (on this
        //  rank)
        bool reusable(const lduMatrix::solver& sol) const;

        //- Copy the solver's matrix to hypre and set BoomerAMG up
        void setup(const lduMatrix::solver& sol);


public:

    //- Runtime type information
    TypeName("hypreAMGHierarchy");


    // Constructors

        //- Construct registered under name in the matrix's mesh database
        hypreAMGHierarchy(const word& name, const lduMatrix& m);

        //- No copy construct
        hypreAMGHierarchy(const hypreAMGHierarchy&) = delete;

        //- No copy assignment
        void operator=(const hypreAMGHierarchy&) = delete;


    //- Destructor
    virtual ~hypreAMGHierarchy();


    // Member Functions

        //- The hierarchy of the solver's field: found in the mesh's
        //  database (set up again if the solver's matrix or the controls
        //  need it) or made there. Collective in a parallel run.
        static hypreAMGHierarchy& New
        (
            const lduMatrix::solver& sol,
            const controls& c
        );

        //- wA = BoomerAMG's approximation of A^-1 rA (cycles V-cycles from
        //  zero)
        void apply(solveScalarField& wA, const solveScalarField& rA) const;

        //- Set-ups and reuses so far
        label nSetups() const { return nSetups_; }
        label nReuses() const { return nReuses_; }

        //- Nothing is written
        virtual bool writeData(Ostream&) const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
