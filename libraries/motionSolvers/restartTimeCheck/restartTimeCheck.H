/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::restartTimeCheck

Description
    Refuses a restart from a time directory that a killed run left half
    written, before any field of it is read (the motion solver is built
    with the mesh, ahead of the fields): otherwise a cut-short field file
    stops the restart with a token error that names neither the time nor
    the cause.

    A time directory written by a solver (it holds uniform/time) is
    incomplete when
      - a file with an OpenFOAM header does not end with the end divider
        that OpenFOAM writes after the data (cut short), or is empty;
      - a file that the initial time directory and the previous written
        time both hold is missing (written at every write time, so not yet
        written at this one).
    The message names the time, the files and the remedy (restart from the
    previous complete time); nothing is deleted.

    Each rank checks its own directory (processorN/<time> when decomposed);
    the collated file handler's processors<N>/ files are not checked.

SourceFiles
    restartTimeCheck.C

\*---------------------------------------------------------------------------*/

#ifndef restartTimeCheck_H
#define restartTimeCheck_H

#include "fileNameList.H"
#include "instantList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

class restartTimeCheck
{
    // Private data

        //- Files of the time directory that are cut short or empty
        fileNameList truncated_;

        //- Files of both the initial and the previous time missing here
        fileNameList missing_;

        //- The written time before this one (empty if there is none)
        word previousTime_;


    // Private Member Functions

        //- Files below dir, relative to it, without a .gz extension
        static fileNameList files(const fileName& dir);

        //- Does the file (or file.gz) end as OpenFOAM ends what it writes
        //  (always true for a file without an OpenFOAM header)
        static bool complete(const fileName& file);

        //- The written times of a case directory, sorted
        static instantList writtenTimes(const fileName& caseDir);


public:

    // Constructors

        //- Check time directory timeName of caseDir
        restartTimeCheck(const fileName& caseDir, const word& timeName);


    // Member Functions

        bool ok() const
        {
            return truncated_.empty() && missing_.empty();
        }

        const fileNameList& truncated() const
        {
            return truncated_;
        }

        const fileNameList& missing() const
        {
            return missing_;
        }

        //- FatalError for an incomplete start time of a restart (a time
        //  directory written by a solver); owner names the caller
        static void checkStart(const Time& runTime, const word& owner);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
