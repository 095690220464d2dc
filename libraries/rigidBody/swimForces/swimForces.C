/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimForces.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::symmTensorField> Foam::swimForces::patchDevRhoReff
(
    const label patchi,
    const volSymmTensorField::Boundary& devReff
) const
{
    // forces::rho(): rhoInf, or the named density field
    if (rhoName_ == "rhoInf")
    {
        return rhoRef_*devReff[patchi];
    }
    return
        lookupObject<volScalarField>(rhoName_).boundaryField()[patchi]
       *devReff[patchi];
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::dictionary Foam::swimForces::forcesDict
(
    const checkedDict& coeffs,
    const scalar rhoInf
)
{
    return forcesDict(coeffs, coeffs, rhoInf);
}


Foam::dictionary Foam::swimForces::forcesDict
(
    const checkedDict& swimmerDict,
    const checkedDict& coeffs,
    const scalar rhoInf
)
{
    dictionary dict;
    dict.add("patches", swimmerDict.get<wordRes>("bodyPatches"));
    dict.add("rho", coeffs.getOrDefault<word>("rho", "rhoInf"));
    dict.add("rhoInf", rhoInf);
    dict.add("p", coeffs.getOrDefault<word>("p", "p"));
    dict.add("U", coeffs.getOrDefault<word>("U", "U"));
    dict.add("CofR", vector::zero);
    dict.add("log", false);
    return dict;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimForces::swimForces
(
    const fvMesh& mesh,
    const checkedDict& coeffs,
    const scalar rhoInf
)
:
    swimForces(mesh, forcesDict(coeffs, rhoInf))
{}


Foam::swimForces::swimForces
(
    const fvMesh& mesh,
    const dictionary& forcesDict
)
:
    functionObjects::forces("swimmerForces", mesh, forcesDict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::swimForces::coeffs
(
    const fvMesh& mesh,
    const labelUList& patchIDs,
    const checkedDict& dict
)
{
    wordList names(patchIDs.size());
    forAll(patchIDs, i)
    {
        names[i] = mesh.boundaryMesh()[patchIDs[i]].name();
    }

    dictionary coeffs;
    coeffs.add("bodyPatches", names);
    for (const word key : {"rho", "p", "U"})
    {
        if (dict.found(key))
        {
            coeffs.add(key, dict.get<word>(key));
        }
    }
    return coeffs;
}


void Foam::swimForces::update()
{
    calcForcesMoment();
}


void Foam::swimForces::calcForcesMoment()
{
    initialise();
    resetFields();

    const volScalarField& p = lookupObject<volScalarField>(pName_);
    const surfaceVectorField::Boundary& Sf = mesh_.Sf().boundaryField();
    const volSymmTensorField::Boundary& devReff =
        viscousStress::New(mesh_).devReff(UName_).boundaryField();

    // A kinematic (incompressible) p and its reference are scaled by rhoInf
    const scalar pRef = pRef_/rho(p);

    // One bin: force_[0], force_[1] (and moment_) are the pressure and
    // viscous parts; Sf points into the body
    for (const label patchi : patchSet_)
    {
        const vectorField arm
        (
            mesh_.C().boundaryField()[patchi] - coordSys_.origin()
        );
        const vectorField fp
        (
            rho(p)*Sf[patchi]*(p.boundaryField()[patchi] - pRef)
        );
        const vectorField fv(Sf[patchi] & patchDevRhoReff(patchi, devReff));

        force_[0][0] += sum(fp);
        force_[1][0] += sum(fv);
        moment_[0][0] += sum(arm ^ fp);
        moment_[1][0] += sum(arm ^ fv);
    }

    Pstream::listCombineGather(force_, plusEqOp<vectorField>());
    Pstream::listCombineGather(moment_, plusEqOp<vectorField>());
    Pstream::listCombineScatter(force_);
    Pstream::listCombineScatter(moment_);
}


Foam::vector Foam::swimForces::pressureForce() const
{
    return sum(force_[0]);
}


Foam::vector Foam::swimForces::viscousForce() const
{
    return sum(force_[1]);
}


Foam::vector Foam::swimForces::moment() const
{
    // The forces object's CofR is the origin
    return sum(moment_[0]) + sum(moment_[1]);
}


void Foam::swimForces::faceForces
(
    const labelUList& patchIDs,
    List<vectorField>& pressure,
    List<vectorField>& viscous
)
{
    initialise();

    const volScalarField& p = lookupObject<volScalarField>(pName_);
    const surfaceVectorField::Boundary& Sf = mesh_.Sf().boundaryField();

    // A kinematic (incompressible) p and its reference are scaled by rhoInf
    const scalar rhoP = rho(p);
    const scalar pRef = pRef_/rhoP;

    // Sf points out of the fluid into the body: p Sf and Sf & devRhoReff
    // (minus the viscous stress) are the forces on the body
    const volSymmTensorField::Boundary& devReff =
        viscousStress::New(mesh_).devReff(UName_).boundaryField();

    pressure.resize(patchIDs.size());
    viscous.resize(patchIDs.size());
    forAll(patchIDs, i)
    {
        const label patchi = patchIDs[i];
        pressure[i] = rhoP*(p.boundaryField()[patchi] - pRef)*Sf[patchi];
        viscous[i] = Sf[patchi] & patchDevRhoReff(patchi, devReff);
    }
}


// ************************************************************************* //
