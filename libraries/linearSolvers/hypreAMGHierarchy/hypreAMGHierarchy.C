/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "hypreAMGHierarchy.H"
#include "processorCouplings.H"
#include "lduInterfaceFieldPtrsList.H"
#include "Time.H"
#include "objectRegistry.H"
#include "UPstream.H"
#include "PstreamReduceOps.H"
#include "profiling.H"

#include <mpi.h>
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>

#include <algorithm>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(hypreAMGHierarchy, 0);
}

const Foam::Enum<Foam::hypreAMGHierarchy::reuse>
Foam::hypreAMGHierarchy::reuseNames
({
    { reuse::matrix, "matrix" },
    { reuse::timeStep, "timeStep" },
    { reuse::never, "never" },
});

const Foam::Enum<Foam::hypreAMGHierarchy::parallelMode>
Foam::hypreAMGHierarchy::parallelModeNames
({
    { parallelMode::global, "global" },
    { parallelMode::blockJacobi, "blockJacobi" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// hypre's numbers for the named choices
const Foam::HashTable<int> coarsenTypes
({
    { "CLJP", 0 }, { "Falgout", 6 }, { "PMIS", 8 }, { "HMIS", 10 }
});
const Foam::HashTable<int> interpTypes
({
    { "classical", 0 }, { "direct", 3 }, { "extendedI", 6 }
});
const Foam::HashTable<int> relaxTypes
({
    { "Jacobi", 0 }, { "GaussSeidel", 3 }, { "symmetricGaussSeidel", 6 },
    { "l1GaussSeidel", 8 }
});

// A named choice: choices (a HashTable of hypre's numbers or an Enum) maps
// the name to its value; an unknown name stops with the keyword and the
// accepted names
template<class Choices, class Value>
Value readChoice
(
    const Foam::dictionary& dict,
    const char* key,
    const Choices& choices,
    const Value deflt
)
{
    using namespace Foam;
    if (!dict.found(key))
    {
        return deflt;
    }
    const word name(dict.get<word>(key));
    if (!choices.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "hypreBoomerAMG: " << key << " '" << name << "' unknown;"
            << " accepted: " << choices.sortedToc() << exit(FatalIOError);
    }
    return choices[name];
}

int readCount
(
    const Foam::dictionary& dict,
    const char* key,
    const int lowest,
    const int deflt
)
{
    using namespace Foam;
    const label v = dict.getOrDefault<label>(key, deflt);
    if (v < lowest)
    {
        FatalIOErrorInFunction(dict)
            << "hypreBoomerAMG: " << key << " " << v << " out of range;"
            << " accepted: integers >= " << lowest << exit(FatalIOError);
    }
    return int(v);
}

// hypre needs MPI: in a serial run it is started here, through OpenFOAM
// (which then finalizes it at exit)
void initHypre()
{
    static bool done = false;
    if (!done)
    {
        done = true;
        Foam::UPstream::initNull();
        HYPRE_Init();
    }
}

void check(const int err, const char* what)
{
    if (err)
    {
        char message[256];
        HYPRE_DescribeError(err, message);
        HYPRE_ClearAllErrors();
        FatalErrorInFunction
            << "hypre: " << what << " failed: " << message
            << Foam::exit(Foam::FatalError);
    }
}

}


// * * * * * * * * * * * * * * * * Controls  * * * * * * * * * * * * * * * * //

Foam::hypreAMGHierarchy::controls::controls(const dictionary& dict)
{
    strongThreshold =
        dict.getOrDefault<scalar>("strongThreshold", strongThreshold);
    if (strongThreshold <= 0 || strongThreshold >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "hypreBoomerAMG: strongThreshold " << strongThreshold
            << " out of range; accepted: 0 < strongThreshold < 1"
            << exit(FatalIOError);
    }
    coarsenType = readChoice(dict, "coarsening", coarsenTypes, coarsenType);
    interpType =
        readChoice(dict, "interpolation", interpTypes, interpType);
    relaxType = readChoice(dict, "smoother", relaxTypes, relaxType);
    aggressiveLevels =
        readCount(dict, "aggressiveLevels", 0, aggressiveLevels);
    maxLevels = readCount(dict, "maxLevels", 1, maxLevels);
    cycles = readCount(dict, "cycles", 1, cycles);
    setupReuse = readChoice(dict, "setupReuse", reuseNames, setupReuse);
    setupInterval = readCount(dict, "setupInterval", 1, setupInterval);
    parallel = readChoice(dict, "parallel", parallelModeNames, parallel);
}


bool Foam::hypreAMGHierarchy::controls::operator==(const controls& c) const
{
    return
        strongThreshold == c.strongThreshold
     && coarsenType == c.coarsenType
     && interpType == c.interpType
     && relaxType == c.relaxType
     && aggressiveLevels == c.aggressiveLevels
     && maxLevels == c.maxLevels
     && cycles == c.cycles
     && setupReuse == c.setupReuse
     && setupInterval == c.setupInterval
     && parallel == c.parallel;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::hypreAMGHierarchy::clear()
{
    if (amg_) { HYPRE_BoomerAMGDestroy(amg_); amg_ = nullptr; }
    if (A_) { HYPRE_IJMatrixDestroy(A_); A_ = nullptr; }
    if (b_) { HYPRE_IJVectorDestroy(b_); b_ = nullptr; }
    if (x_) { HYPRE_IJVectorDestroy(x_); x_ = nullptr; }
}


bool Foam::hypreAMGHierarchy::global() const
{
    return controls_.parallel == parallelMode::global && UPstream::parRun();
}


bool Foam::hypreAMGHierarchy::reusable(const lduMatrix::solver& sol) const
{
    const lduMatrix& m = sol.matrix();
    if (!amg_ || controls_.setupReuse == reuse::never)
    {
        return false;
    }
    const lduAddressing& addr = m.lduAddr();
    if (addr.size() != n_)
    {
        return false;
    }
    if (controls_.setupReuse == reuse::timeStep)
    {
        const label steps =
            m.mesh().thisDb().time().timeIndex() - setupTimeIndex_;
        return steps >= 0 && steps < controls_.setupInterval;
    }
    if
    (
        addr.lowerAddr() != lowerAddr_
     || addr.upperAddr() != upperAddr_
    )
    {
        return false;
    }
    return
        m.diag() == diag_
     && m.upper() == upper_
     && m.lower() == lower_
     && (
            !global()
         || processorCouplings::coefficients(sol) == couplings_
        );
}


void Foam::hypreAMGHierarchy::setup(const lduMatrix::solver& sol)
{
    const lduMatrix& m = sol.matrix();
    addProfiling(setup, "hypreBoomerAMG::setup");
    initHypre();
    clear();

    const lduAddressing& addr = m.lduAddr();
    const labelUList& l = addr.lowerAddr();
    const labelUList& u = addr.upperAddr();
    const scalarField& diag = m.diag();
    const scalarField& upper = m.upper();
    const scalarField& lower = m.lower();

    n_ = addr.size();
    lowerAddr_ = l;
    upperAddr_ = u;
    diag_ = diag;
    upper_ = upper;
    lower_ = lower;
    setupTimeIndex_ = m.mesh().thisDb().time().timeIndex();

    // Global: the rows numbered rank by rank, with the couplings to the
    // other ranks' cells; otherwise this rank's rows alone
    const bool world = global();
    labelList cRow, cColumn;
    couplings_.clear();
    HYPRE_BigInt first = 0;
    if (world)
    {
        const processorCouplings c(sol);
        first = c.rows().localStart();
        cRow = c.row();
        cColumn = c.column();
        couplings_ = c.coeff();
    }

    // Rows in CSR order: the diagonal, the faces' coefficients (in the row
    // of l the upper, in the row of u the lower), the couplings
    labelList rowStart(n_ + 1, 0);
    for (label i = 0; i < n_; ++i)
    {
        rowStart[i + 1] = 1;
    }
    forAll(l, facei)
    {
        ++rowStart[l[facei] + 1];
        ++rowStart[u[facei] + 1];
    }
    // (the donor's side of a remote-donor pair is all zeros: left out)
    forAll(cRow, k)
    {
        if (couplings_[k] != 0)
        {
            ++rowStart[cRow[k] + 1];
        }
    }
    for (label i = 0; i < n_; ++i)
    {
        rowStart[i + 1] += rowStart[i];
    }
    const label nnz = rowStart[n_];
    List<HYPRE_BigInt> cols(nnz);
    List<HYPRE_Complex> values(nnz);
    labelList next(SubList<label>(rowStart, n_));
    for (label i = 0; i < n_; ++i)
    {
        cols[next[i]] = first + i;
        values[next[i]++] = diag[i];
    }
    forAll(l, facei)
    {
        const label a = l[facei], b = u[facei];
        cols[next[a]] = first + b;
        values[next[a]++] = upper[facei];
        cols[next[b]] = first + a;
        values[next[b]++] = lower[facei];
    }
    forAll(cRow, k)
    {
        if (couplings_[k] != 0)
        {
            const label a = cRow[k];
            cols[next[a]] = cColumn[k];
            values[next[a]++] = couplings_[k];
        }
    }

    // Each row's entries in column order, one per column: a cell coupled to
    // another rank's cell through a processor face and as its remote donor
    // has two entries of one column, which hypre would not add up. The rows
    // are compacted in place; entries in this rank's columns (hypre's diag
    // part) and in others' (offd) counted for the allocation.
    const HYPRE_BigInt last = first + n_ - 1;
    List<HYPRE_BigInt> rows(n_);
    List<HYPRE_Int> nCols(n_), nDiag(n_), nOffd(n_);
    std::vector<std::pair<HYPRE_BigInt, HYPRE_Complex>> row;
    label w = 0;
    for (label i = 0; i < n_; ++i)
    {
        row.clear();
        for (label k = rowStart[i]; k < rowStart[i + 1]; ++k)
        {
            row.emplace_back(cols[k], values[k]);
        }
        std::sort
        (
            row.begin(), row.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; }
        );
        const label start = w;
        nDiag[i] = nOffd[i] = 0;
        for (std::size_t k = 0; k < row.size(); ++k)
        {
            if (w > start && cols[w - 1] == row[k].first)
            {
                values[w - 1] += row[k].second;
                continue;
            }
            cols[w] = row[k].first;
            values[w] = row[k].second;
            ++(cols[w] >= first && cols[w] <= last ? nDiag[i] : nOffd[i]);
            ++w;
        }
        rows[i] = first + i;
        nCols[i] = w - start;
    }

    const MPI_Comm comm = world ? MPI_COMM_WORLD : MPI_COMM_SELF;
    check(HYPRE_IJMatrixCreate(comm, first, last, first, last, &A_),
        "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(A_, HYPRE_PARCSR), "SetObjectType");
    check
    (
        HYPRE_IJMatrixSetDiagOffdSizes(A_, nDiag.cdata(), nOffd.cdata()),
        "SetDiagOffdSizes"
    );
    check(HYPRE_IJMatrixInitialize(A_), "IJMatrixInitialize");
    check
    (
        HYPRE_IJMatrixSetValues
        (
            A_, n_, nCols.data(), rows.cdata(), cols.cdata(), values.cdata()
        ),
        "IJMatrixSetValues"
    );
    check(HYPRE_IJMatrixAssemble(A_), "IJMatrixAssemble");

    for (hypre_IJVector_struct** v : {&b_, &x_})
    {
        check(HYPRE_IJVectorCreate(comm, first, last, v), "IJVectorCreate");
        check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "SetObjectType");
        check(HYPRE_IJVectorInitialize(*v), "IJVectorInitialize");
        check(HYPRE_IJVectorAssemble(*v), "IJVectorAssemble");
    }

    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parb, parx;
    HYPRE_IJMatrixGetObject(A_, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(b_, reinterpret_cast<void**>(&parb));
    HYPRE_IJVectorGetObject(x_, reinterpret_cast<void**>(&parx));

    check(HYPRE_BoomerAMGCreate(&amg_), "BoomerAMGCreate");
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetMaxIter(amg_, controls_.cycles);
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetStrongThreshold(amg_, controls_.strongThreshold);
    HYPRE_BoomerAMGSetCoarsenType(amg_, controls_.coarsenType);
    HYPRE_BoomerAMGSetInterpType(amg_, controls_.interpType);
    HYPRE_BoomerAMGSetRelaxType(amg_, controls_.relaxType);
    HYPRE_BoomerAMGSetAggNumLevels(amg_, controls_.aggressiveLevels);
    HYPRE_BoomerAMGSetMaxLevels(amg_, controls_.maxLevels);
    check(HYPRE_BoomerAMGSetup(amg_, parA, parb, parx), "BoomerAMGSetup");

    ++nSetups_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hypreAMGHierarchy::hypreAMGHierarchy
(
    const word& name,
    const lduMatrix& m
)
:
    regIOobject
    (
        IOobject
        (
            name,
            m.mesh().thisDb().time().timeName(),
            m.mesh().thisDb(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    )
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::hypreAMGHierarchy::~hypreAMGHierarchy()
{
    clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::hypreAMGHierarchy& Foam::hypreAMGHierarchy::New
(
    const lduMatrix::solver& sol,
    const controls& c
)
{
    const lduMatrix& m = sol.matrix();
    const word& fieldName = sol.fieldName();
    const objectRegistry& db = m.mesh().thisDb();
    const word name(typeName + ":" + fieldName);

    hypreAMGHierarchy* h = db.getObjectPtr<hypreAMGHierarchy>(name);
    if (!h)
    {
        h = new hypreAMGHierarchy(name, m);
        regIOobject::store(h);
    }
    if (!(h->controls_ == c))
    {
        h->controls_ = c;
        h->clear();
    }
    bool reuse = h->reusable(sol);
    if (h->global())
    {
        // One set-up for all ranks: rebuilt when any rank's matrix needs it
        reduce(reuse, andOp<bool>());
    }
    if (reuse)
    {
        ++h->nReuses_;
    }
    else
    {
        h->setup(sol);
    }
    return *h;
}


void Foam::hypreAMGHierarchy::apply
(
    solveScalarField& wA,
    const solveScalarField& rA
) const
{
    addProfiling(cycle, "hypreBoomerAMG::cycle");
    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parb, parx;
    HYPRE_IJMatrixGetObject(A_, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(b_, reinterpret_cast<void**>(&parb));
    HYPRE_IJVectorGetObject(x_, reinterpret_cast<void**>(&parx));

    HYPRE_Complex* b = hypre_VectorData(hypre_ParVectorLocalVector(parb));
    HYPRE_Complex* x = hypre_VectorData(hypre_ParVectorLocalVector(parx));
    for (label i = 0; i < n_; ++i)
    {
        b[i] = rA[i];
        x[i] = 0;
    }
    // A fixed number of cycles with tolerance 0 "does not converge": that
    // flag is expected, any other is an error
    const int err = HYPRE_BoomerAMGSolve(amg_, parA, parb, parx);
    HYPRE_ClearError(HYPRE_ERROR_CONV);
    check(err & ~HYPRE_ERROR_CONV, "BoomerAMGSolve");
    for (label i = 0; i < n_; ++i)
    {
        wA[i] = x[i];
    }
}


// ************************************************************************* //
