/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "restartTimeCheck.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "HashSet.H"
#include <iterator>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- "a, b, c"
std::string joined(const Foam::fileNameList& names)
{
    std::string result;
    for (const Foam::fileName& name : names)
    {
        result += (result.empty() ? "" : ", ") + name;
    }
    return result;
}

}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileNameList Foam::restartTimeCheck::files(const fileName& dir)
{
    // readDir gives file.gz as file
    DynamicList<fileName> result(readDir(dir, fileName::FILE));
    for (const fileName& sub : readDir(dir, fileName::DIRECTORY))
    {
        for (const fileName& f : files(dir/sub))
        {
            result.append(sub/f);
        }
    }
    return fileNameList(std::move(result));
}


bool Foam::restartTimeCheck::complete(const fileName& file)
{
    // IFstream reads file.gz transparently
    IFstream is(file);
    if (!is.good())
    {
        return false;
    }
    std::istream& stream = is.stdStream();
    const std::string text
    (
        (std::istreambuf_iterator<char>(stream)),
        std::istreambuf_iterator<char>()
    );
    if (text.empty())
    {
        return false;
    }
    if (text.substr(0, 4096).find("FoamFile") == std::string::npos)
    {
        return true;
    }

    // IOobject::writeEndDivider closes every file OpenFOAM writes
    const std::string divider = "*** //";
    const auto end = text.find_last_not_of(" \t\r\n");
    return
        end != std::string::npos
     && end + 1 >= divider.size()
     && text.compare(end + 1 - divider.size(), divider.size(), divider) == 0;
}


Foam::instantList Foam::restartTimeCheck::writtenTimes(const fileName& caseDir)
{
    DynamicList<instant> times;
    for (const fileName& dir : readDir(caseDir, fileName::DIRECTORY))
    {
        scalar value;
        if (readScalar(dir, value))
        {
            times.append(instant(value, dir));
        }
    }
    instantList result(std::move(times));
    Foam::sort(result);
    return result;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::restartTimeCheck::restartTimeCheck
(
    const fileName& caseDir,
    const word& timeName
)
:
    truncated_(),
    missing_(),
    previousTime_()
{
    const fileNameList here(files(caseDir/timeName));
    DynamicList<fileName> truncated;
    for (const fileName& f : here)
    {
        if (!complete(caseDir/timeName/f))
        {
            truncated.append(f);
        }
    }
    truncated_ = std::move(truncated);

    // What the initial and the previous written time both hold is written
    // at every write time (the fields read at the start)
    const instantList times(writtenTimes(caseDir));
    label current = -1;
    forAll(times, i)
    {
        if (times[i].name() == timeName)
        {
            current = i;
        }
    }
    if (current >= 1)
    {
        previousTime_ = times[current - 1].name();
    }
    if (current >= 2)
    {
        const HashSet<fileName> present(here);
        const HashSet<fileName> initial(files(caseDir/times[0].name()));
        DynamicList<fileName> missing;
        for (const fileName& f : files(caseDir/previousTime_))
        {
            if (initial.found(f) && !present.found(f))
            {
                missing.append(f);
            }
        }
        missing_ = std::move(missing);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::restartTimeCheck::checkStart(const Time& runTime, const word& owner)
{
    const fileName caseDir(runTime.path());
    const word timeName(runTime.timeName());

    // Only a time written by a solver: the initial directory is the user's
    if (!isFile(caseDir/timeName/"uniform"/"time", true))
    {
        return;
    }

    const restartTimeCheck check(caseDir, timeName);
    if (check.ok())
    {
        return;
    }

    FatalErrorInFunction
        << owner << ": the restart time " << timeName << " ("
        << caseDir/timeName << ") is incomplete, probably because the run"
        << " was stopped while writing it." << nl;
    if (check.truncated().size())
    {
        FatalError
            << "    Cut short (no OpenFOAM end divider) or empty: "
            << joined(check.truncated()).c_str() << nl;
    }
    if (check.missing().size())
    {
        FatalError
            << "    Missing (written at time " << check.previousTime_
            << " and present initially): " << joined(check.missing()).c_str()
            << nl;
    }
    FatalError
        << "Restart from the last complete time, e.g. with 'startFrom"
        << " startTime; startTime " << check.previousTime_ << ";' in"
        << " system/controlDict, or move " << timeName << " out of the case."
        << " Nothing has been deleted." << exit(FatalError);
}


// ************************************************************************* //
