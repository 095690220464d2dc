/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::processorCouplings

Description
    The entries of a decomposed lduMatrix that couple a rank's rows to
    another rank's cells, as rows of one matrix over all ranks: each local
    row's global number (globalIndex of the cells, rank by rank) and, for
    every face of the solver's processor interfaces, the local row, the
    global column of the cell on the other side, and the coefficient.

    The interfaces are the solver's (its field's coupled patches) whose
    lduInterface - the matrix mesh's interface of the same index - derives
    from processorLduInterface: the processor patches and, on v1912's
    decomposed overset meshes, the interfaces of the remote donors
    (lduPrimitiveProcessorInterface) that dynamicOversetFvMesh adds while it
    solves. The mesh's interface is the one to ask: the field's
    (calculatedProcessorFvPatchField) refers to a stand-in processor patch
    for its lduInterfaceField base. Other coupled interfaces (cyclics) are
    not rank couplings and are left out. Of a remote-donor pair, the
    donor's side (the cells it sends) has zero coefficients: only the
    acceptor's rows hold the donor weights.

    The global column is the other side's own global cell number, sent
    through the interface itself (initInternalFieldTransfer, the transfer
    OpenFOAM's matrix product uses for the field), so each face gets the
    number of the very cell whose value the product would receive.

    Sign: lduMatrix::Amul subtracts interfaceBouCoeffs times the other
    side's value from the row (result -= coeff*psi_nbr), so the matrix's
    coefficient is minus the interface coefficient.

SourceFiles
    processorCouplings.C

\*---------------------------------------------------------------------------*/

#ifndef processorCouplings_H
#define processorCouplings_H

#include "lduMatrix.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class processorCouplings Declaration
\*---------------------------------------------------------------------------*/

class processorCouplings
{
    // Private Data

        //- Global numbering of the rows (cells), rank by rank
        globalIndex rows_;

        //- For every coupling: local row, global column, coefficient
        labelList row_;
        labelList column_;
        scalarField coeff_;


public:

    // Constructors

        //- The couplings of the solver's matrix through its interfaces
        //- (collective: every rank constructs at once)
        explicit processorCouplings(const lduMatrix::solver& sol);


    // Member Functions

        //- The interfaces of the solver's matrix that couple ranks (null
        //- where none)
        static lduInterfacePtrsList rankInterfaces
        (
            const lduMatrix::solver& sol
        );

        //- The matrix's coefficients of the couplings, in the order of the
        //- constructor's (interface by interface, face by face)
        static scalarField coefficients(const lduMatrix::solver& sol);

        //- Global numbering of the rows
        const globalIndex& rows() const { return rows_; }

        //- Local row of every coupling
        const labelList& row() const { return row_; }

        //- Global column of every coupling
        const labelList& column() const { return column_; }

        //- Coefficient of every coupling
        const scalarField& coeff() const { return coeff_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
