/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "hypreBoomerAMG.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(hypreBoomerAMG, 0);

    lduMatrix::preconditioner::
        addsymMatrixConstructorToTable<hypreBoomerAMG>
        addhypreBoomerAMGSymMatrixConstructorToTable_;

    lduMatrix::preconditioner::
        addasymMatrixConstructorToTable<hypreBoomerAMG>
        addhypreBoomerAMGAsymMatrixConstructorToTable_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hypreBoomerAMG::hypreBoomerAMG
(
    const lduMatrix::solver& sol,
    const dictionary& controls
)
:
    lduMatrix::preconditioner(sol),
    hierarchy_
    (
        hypreAMGHierarchy::New(sol, hypreAMGHierarchy::controls(controls))
    )
{
    if (debug)
    {
        Info<< typeName << ": " << sol.fieldName() << " set-ups "
            << hierarchy_.nSetups() << " reuses " << hierarchy_.nReuses()
            << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::hypreBoomerAMG::precondition
(
    solveScalarField& wA,
    const solveScalarField& rA,
    const direction
) const
{
    hierarchy_.apply(wA, rA);
}


// ************************************************************************* //
