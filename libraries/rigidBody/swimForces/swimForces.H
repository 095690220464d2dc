/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::swimForces

Description
    The fluid force on a swimmer's patches, split into its pressure and
    viscous parts, computed with OpenFOAM's forces function object (so the
    viscous stress is the laminar or turbulent effective one and the
    incompressible kinematic pressure is scaled by rhoInf). The result is
    summed over all processors.

    The viscous stress is the mesh's shared viscousStress: evaluated once
    per state of the flow for all swimmers and consumers, so that the
    swimmers of a school and their metrics do not each evaluate it over
    the whole mesh. The integration is the forces object's (same patches,
    order and arithmetic, so the same numbers).

    faceForces() gives the same two parts face by face (traction times face
    area, on this processor's faces), for integrals weighted by a surface
    velocity such as the swimmer's input power.

Usage
    Built from swimmerMotionCoeffs:
    \verbatim
    bodyPatches     (foil);
    rho             rhoInf;     // optional: density field name or rhoInf
    rhoInf          1000;       // [kg/m^3], incompressible runs
    p               p;          // optional field names
    U               U;
    \endverbatim

SourceFiles
    swimForces.C

\*---------------------------------------------------------------------------*/

#ifndef swimForces_H
#define swimForces_H

#include "checkedDict.H"
#include "forces.H"
#include "viscousStress.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class swimForces
:
    public functionObjects::forces
{
    // Private Member Functions

        //- The viscous stress times the density on a patch: devRhoReff's
        //  patch values, from the shared kinematic stress
        tmp<symmTensorField> patchDevRhoReff
        (
            const label patchi,
            const volSymmTensorField::Boundary& devReff
        ) const;


public:

    // Static Member Functions

        //- The forces function object's dictionary from swimmerMotionCoeffs
        static dictionary forcesDict
        (
            const checkedDict& coeffs,
            const scalar rhoInf
        );

        //- The same for one swimmer of a school: its bodyPatches from
        //- swimmerDict, the field names and rho from the shared coeffs
        static dictionary forcesDict
        (
            const checkedDict& swimmerDict,
            const checkedDict& coeffs,
            const scalar rhoInf
        );


    // Constructors

        //- From the forces function object's dictionary (forcesDict)
        swimForces(const fvMesh& mesh, const dictionary& forcesDict);

        swimForces
        (
            const fvMesh& mesh,
            const checkedDict& coeffs,
            const scalar rhoInf
        );


    // Member Functions

        //- The coefficients (as from swimmerMotionCoeffs) for the given
        //  patches, with the optional rho, p and U entries of dict
        static dictionary coeffs
        (
            const fvMesh& mesh,
            const labelUList& patchIDs,
            const checkedDict& dict
        );

        //- Integrate the forces of the current fields
        void update();

        //- The same (forces' interface): pressure and viscous force and
        //  moment, the viscous stress the shared one
        virtual void calcForcesMoment();

        //- Pressure part [N]
        vector pressureForce() const;

        //- Viscous part [N]
        vector viscousForce() const;

        //- Total [N]
        vector total() const
        {
            return pressureForce() + viscousForce();
        }

        //- Moment of the total force about the global origin [N m]
        vector moment() const;

        //- Pressure and viscous force [N] on every face of the patches
        //  (this processor's faces) from the current fields
        void faceForces
        (
            const labelUList& patchIDs,
            List<vectorField>& pressure,
            List<vectorField>& viscous
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
