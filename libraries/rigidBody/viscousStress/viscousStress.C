/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "viscousStress.H"
#include "turbulentTransportModel.H"
#include "fvcGrad.H"
#include "profiling.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(viscousStress, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{

template<class FieldType>
Foam::label latestEvent(const Foam::fvMesh& mesh, Foam::label event)
{
    for (const FieldType* field : mesh.lookupClass<FieldType>())
    {
        event = Foam::max(event, field->eventNo());
    }
    return event;
}

}


bool Foam::viscousStress::cacheSwitch(const fvMesh& mesh)
{
    const word name("viscousStressCache");
    const int global = debug::optimisationSwitch(name.c_str(), 1);
    return mesh.time().controlDict().subOrEmptyDict("OptimisationSwitches")
        .getOrDefault<int>(name, global) != 0;
}


Foam::label Foam::viscousStress::latestFieldEvent() const
{
    label event = -1;
    event = latestEvent<volScalarField>(mesh_, event);
    event = latestEvent<volVectorField>(mesh_, event);
    event = latestEvent<volSymmTensorField>(mesh_, event);
    event = latestEvent<volSphericalTensorField>(mesh_, event);
    event = latestEvent<volTensorField>(mesh_, event);
    return event;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::viscousStress::evaluate(const word& UName) const
{
    addProfiling(stress, "viscousStress::evaluate");
    ++evaluations_;

    typedef incompressible::turbulenceModel turbulenceModel;
    if (mesh_.foundObject<turbulenceModel>(turbulenceModel::propertiesName))
    {
        return mesh_.lookupObject<turbulenceModel>
        (
            turbulenceModel::propertiesName
        ).devReff();
    }

    const volVectorField* UPtr = mesh_.findObject<volVectorField>(UName);
    if (!UPtr)
    {
        FatalErrorInFunction
            << "No velocity field '" << UName << "' on mesh "
            << mesh_.name() << " for the viscous stress"
            << exit(FatalError);
    }
    const volVectorField& U = *UPtr;

    if (mesh_.foundObject<transportModel>("transportProperties"))
    {
        return
           -mesh_.lookupObject<transportModel>("transportProperties").nu()
           *dev(twoSymm(fvc::grad(U)));
    }
    if (mesh_.foundObject<dictionary>("transportProperties"))
    {
        const dimensionedScalar nu
        (
            "nu",
            dimViscosity,
            mesh_.lookupObject<dictionary>("transportProperties")
        );
        return -nu*dev(twoSymm(fvc::grad(U)));
    }

    FatalErrorInFunction
        << "No incompressible turbulence model ("
        << turbulenceModel::propertiesName << ") and no transport model"
        << " (transportProperties) on mesh " << mesh_.name() << ": the"
        << " viscous stress on the swimmers' walls needs one"
        << exit(FatalError);
    return nullptr;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousStress::viscousStress(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, viscousStress>(mesh),
    cache_(cacheSwitch(mesh)),
    stress_(),
    UName_(),
    event_(-1),
    evaluations_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volSymmTensorField&
Foam::viscousStress::devReff(const word& UName) const
{
    const label event = latestFieldEvent();
    // The evaluation exchanges processor-boundary values: every processor
    // evaluates when any has to
    const bool stale = returnReduce
    (
        !cache_ || !stress_ || UName != UName_ || event != event_,
        orOp<bool>()
    );
    if (stale)
    {
        // Not registered: a stored field would count as one of the flow's
        // and clash with the temporaries of the same name
        stress_.reset(evaluate(UName).ptr());
        stress_->checkOut();
        UName_ = UName;
        event_ = event;
    }
    return *stress_;
}


bool Foam::viscousStress::movePoints()
{
    stress_.clear();
    return true;
}


// ************************************************************************* //
