/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::viscousStress

Description
    The deviatoric effective stress of an incompressible flow, divided by
    the density (devReff = -nu_eff dev(2 symm(grad U)) for a Newtonian or
    eddy-viscosity model; the turbulence model's devReff() when one is
    registered, else -nu dev(2 symm(grad U)) from the transport model),
    evaluated once per state of the flow and shared by everything that
    integrates wall tractions: every swimmer's forces, the input power of
    its controller's observation, swimmingPerformance and finRegionLoads
    (all through swimForces). A school of N swimmers then evaluates the
    stress over the whole mesh once per state instead of once per swimmer
    and consumer.

    One object per mesh (a MoveableMeshObject). The stored stress is
    reused while the flow has not changed since it was evaluated: the mesh
    has not moved (movePoints() drops it) and no registered volume field
    has been modified. Every write access to a field (solving for it,
    assigning it, evaluating its boundary conditions) gives it a new event
    number (regIOobject::eventNo()); the key is the largest event number of
    the mesh's volume fields, so a new velocity, eddy viscosity, Reynolds
    stress or viscosity, within a time step as between coupling iterations,
    makes the next call evaluate the stress again (on every processor when
    any has to: the evaluation exchanges processor-boundary values). The
    body's forces at the start of a step, the metrics at the end of the one
    before and the history row at a write time see the same fields: one
    evaluation.

    The optimisation switch viscousStressCache (OptimisationSwitches of the
    case's system/controlDict, else of OpenFOAM's etc/controlDict; default
    1) set to 0 evaluates the stress on every call, as each consumer did on
    its own before (a check that sharing changes nothing).

SourceFiles
    viscousStress.C

\*---------------------------------------------------------------------------*/

#ifndef viscousStress_H
#define viscousStress_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class viscousStress
:
    public MeshObject<fvMesh, MoveableMeshObject, viscousStress>
{
    // Private data

        //- Reuse the stress while the flow is unchanged
        //  (viscousStressCache)
        const bool cache_;

        //- The last evaluated stress (not registered)
        mutable autoPtr<volSymmTensorField> stress_;

        //- Name of the velocity it was evaluated from
        mutable word UName_;

        //- The fields' largest event number at that evaluation
        mutable label event_;

        //- Number of evaluations so far
        mutable label evaluations_;


    // Private Member Functions

        //- viscousStressCache of the case's controlDict, else the global
        static bool cacheSwitch(const fvMesh& mesh);

        //- The largest event number of the mesh's registered volume fields
        label latestFieldEvent() const;

        //- The stress of the current fields
        tmp<volSymmTensorField> evaluate(const word& UName) const;


public:

    //- Runtime type information
    TypeName("viscousStress");


    // Constructors

        explicit viscousStress(const fvMesh& mesh);


    // Member Functions

        //- The stress of the current fields, U the velocity field's name
        //  [m^2/s^2]
        const volSymmTensorField& devReff(const word& UName) const;

        //- Number of evaluations of the stress so far
        label evaluations() const
        {
            return evaluations_;
        }

        //- The mesh has moved: the stress is evaluated again
        virtual bool movePoints();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
