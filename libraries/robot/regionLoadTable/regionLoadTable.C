/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "regionLoadTable.H"
#include "IFstream.H"
#include "error.H"
#include "HashTable.H"
#include "DynamicList.H"

#include <regex>
#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::regionLoadTable::interpolate
(
    const List<vector>& series,
    const scalar t
) const
{
    const scalar tol = 1e-9*max(scalar(1), mag(times_.last()));
    if (times_.size() < 2 || t < times_.first() - tol || t > times_.last() + tol)
    {
        FatalErrorInFunction
            << "Time " << t << " s lies outside the loads of " << file_
            << " (" << (times_.size() ? times_.first() : 0) << " to "
            << (times_.size() ? times_.last() : 0) << " s)"
            << exit(FatalError);
    }

    // First time above t, then linear between it and the one before
    label hi = 1;
    while (hi < times_.size() - 1 && times_[hi] < t)
    {
        ++hi;
    }
    const scalar w =
        min(max((t - times_[hi - 1])/(times_[hi] - times_[hi - 1]), 0.0), 1.0);
    return (1 - w)*series[hi - 1] + w*series[hi];
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regionLoadTable::regionLoadTable(const fileName& file)
:
    file_(file),
    regions_(),
    momentPoint_(Zero),
    times_(),
    forces_(),
    moments_()
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read the region loads " << file
            << " (a finRegionLoads function object's regionLoads.dat)"
            << exit(FatalError);
    }

    const std::string number = "([-+0-9.eE]+)";
    const std::regex regionLine
    (
        "^# region (\\S+): longitudinal \\[" + number + ", " + number
      + "\\] m, lateral \\[" + number + ", " + number + "\\] m, ([0-9]+) faces"
    );
    const std::regex pointLine
    (
        "moment point \\(" + number + " " + number + " " + number + "\\)"
    );

    DynamicList<region> regions;
    HashTable<label> column;
    label nColumns = 0;
    bool havePoint = false;
    DynamicList<scalar> times;
    DynamicList<List<scalar>> rows;

    std::string line;
    label lineNo = 0;
    while (is.good() && !is.eof())
    {
        is.getLine(line);
        ++lineNo;
        std::smatch m;
        if (line.empty())
        {
            continue;
        }
        if (line[0] == '#')
        {
            if (std::regex_search(line, m, regionLine))
            {
                regions.append
                (
                    region
                    {
                        word(m[1].str()),
                        Pair<scalar>(std::stod(m[2]), std::stod(m[3])),
                        Pair<scalar>(std::stod(m[4]), std::stod(m[5])),
                        label(std::stol(m[6]))
                    }
                );
            }
            else if (std::regex_search(line, m, pointLine))
            {
                momentPoint_ =
                    point(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
                havePoint = true;
            }
            else if (line.compare(0, 7, "# time ") == 0)
            {
                // Column names are the tokens that are not units ("[N]",
                // "[N m]")
                std::istringstream tokens(line.substr(1));
                std::string token;
                column.clear();
                nColumns = 0;
                while (tokens >> token)
                {
                    if
                    (
                        token.find('[') == std::string::npos
                     && token.find(']') == std::string::npos
                    )
                    {
                        column.set(word(token), nColumns++);
                    }
                }
            }
            continue;
        }

        std::istringstream values(line);
        DynamicList<scalar> row;
        scalar x;
        while (values >> x)
        {
            row.append(x);
        }
        if (!values.eof() || row.size() != nColumns)
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": expected "
                << nColumns << " numbers (the header's columns), got "
                << "'" << line.substr(0, 60) << "...'" << exit(FatalError);
        }
        if (times.size() && !(row[0] > times.last()))
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": time " << row[0]
                << " does not follow " << times.last() << " (a restarted"
                << " run's overlapping rows: give one continuous history)"
                << exit(FatalError);
        }
        times.append(row[0]);
        rows.append(List<scalar>(std::move(row)));
    }

    if (regions.empty() || !havePoint || !column.found("time"))
    {
        FatalErrorInFunction
            << file << " has no finRegionLoads header (the '# region' lines,"
            << " the moment point and the '# time' column names)"
            << exit(FatalError);
    }
    if (times.size() < 2)
    {
        FatalErrorInFunction
            << file << " holds " << times.size() << " time(s), at least 2"
            << " are needed" << exit(FatalError);
    }

    regions_.transfer(regions);
    times_.transfer(times);
    forces_.setSize(regions_.size(), List<vector>(times_.size(), Zero));
    moments_.setSize(regions_.size(), List<vector>(times_.size(), Zero));

    const FixedList<word, 3> axes({"xi", "eta", "zeta"});
    forAll(regions_, i)
    {
        const word& name = regions_[i].name;
        for (label d = 0; d < 3; ++d)
        {
            for (const word kind : {"Fp", "Fv", "Mp", "Mv"})
            {
                const word key = name + "_" + kind + "_" + axes[d];
                if (!column.found(key))
                {
                    FatalErrorInFunction
                        << file << ": no column " << key << " for region "
                        << name << exit(FatalError);
                }
                const label col = column[key];
                List<vector>& series = kind[0] == 'F' ? forces_[i] : moments_[i];
                forAll(rows, r)
                {
                    series[r][d] += rows[r][col];
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::regionLoadTable::names() const
{
    wordList result(regions_.size());
    forAll(regions_, i)
    {
        result[i] = regions_[i].name;
    }
    return result;
}


Foam::label Foam::regionLoadTable::find(const word& name) const
{
    forAll(regions_, i)
    {
        if (regions_[i].name == name)
        {
            return i;
        }
    }
    return -1;
}


Foam::vector Foam::regionLoadTable::force(const label i, const scalar t) const
{
    return interpolate(forces_[i], t);
}


Foam::vector Foam::regionLoadTable::moment(const label i, const scalar t) const
{
    return interpolate(moments_[i], t);
}


// ************************************************************************* //
