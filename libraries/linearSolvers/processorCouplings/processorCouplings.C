/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "processorCouplings.H"
#include "processorLduInterface.H"
#include "lduInterfaceFieldPtrsList.H"
#include "lduMesh.H"
#include "UPstream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorCouplings::processorCouplings(const lduMatrix::solver& sol)
:
    rows_(sol.matrix().diag().size()),
    coeff_(coefficients(sol))
{
    const lduInterfacePtrsList faces(rankInterfaces(sol));

    // Every rank sends its cells' global numbers through its couplings
    const labelList own(identity(rows_.localSize(), rows_.localStart()));
    const UPstream::commsTypes comms = UPstream::commsTypes::nonBlocking;
    const label nRequests = UPstream::nRequests();
    forAll(faces, i)
    {
        if (faces.set(i))
        {
            faces[i].initInternalFieldTransfer(comms, own);
        }
    }
    UPstream::waitRequests(nRequests);

    row_.setSize(coeff_.size());
    column_.setSize(coeff_.size());
    label k = 0;
    forAll(faces, i)
    {
        if (faces.set(i))
        {
            const labelUList& cells = faces[i].faceCells();
            const labelField other(faces[i].internalFieldTransfer(comms, own));
            forAll(cells, facei)
            {
                row_[k] = cells[facei];
                column_[k] = other[facei];
                ++k;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::lduInterfacePtrsList Foam::processorCouplings::rankInterfaces
(
    const lduMatrix::solver& sol
)
{
    const lduInterfaceFieldPtrsList& fields = sol.interfaces();
    const lduInterfacePtrsList mesh(sol.matrix().mesh().interfaces());
    lduInterfacePtrsList faces(fields.size());
    forAll(fields, i)
    {
        if
        (
            fields.set(i)
         && i < mesh.size()
         && mesh.set(i)
         && isA<processorLduInterface>(mesh[i])
        )
        {
            faces.set(i, &mesh[i]);
        }
    }
    return faces;
}


Foam::scalarField Foam::processorCouplings::coefficients
(
    const lduMatrix::solver& sol
)
{
    const lduInterfacePtrsList faces(rankInterfaces(sol));
    const FieldField<Field, scalar>& bouCoeffs = sol.interfaceBouCoeffs();
    label n = 0;
    forAll(faces, i)
    {
        if (faces.set(i))
        {
            n += faces[i].faceCells().size();
        }
    }
    scalarField c(n);
    label k = 0;
    forAll(faces, i)
    {
        if (faces.set(i))
        {
            const scalarField& b = bouCoeffs[i];
            if (b.size() != faces[i].faceCells().size())
            {
                FatalErrorInFunction
                    << "interface " << i << " of " << sol.fieldName()
                    << ": " << b.size() << " coefficients for "
                    << faces[i].faceCells().size() << " faces"
                    << abort(FatalError);
            }
            for (const scalar bi : b)
            {
                c[k++] = -bi;
            }
        }
    }
    return c;
}


// ************************************************************************* //
