/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::outputColumns

Description
    The columns of a postProcessing table (name, unit, description) and the
    commented header that names them: one numbered line per column, then a
    line of the column names, which swimFoam's readers (utilities/python,
    swimfoam.read_table) take the columns from.

    \verbatim
    # Columns:
    #   1  time [s]  time
    #   2  x [m]  position of the body along e
    # time x
    \endverbatim

SourceFiles
    outputColumns.C

\*---------------------------------------------------------------------------*/

#ifndef outputColumns_H
#define outputColumns_H

#include "DynamicList.H"
#include "Ostream.H"

#include <cstddef>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class outputColumns
{
public:

    //- A column of an output table
    struct column
    {
        const char* name;
        const char* unit;
        const char* description;
    };


private:

    // Private data

        DynamicList<column> columns_;


public:

    // Member Functions

        //- Append a column
        void append(const column& c)
        {
            columns_.append(c);
        }

        //- Append the columns of a table
        template<std::size_t N>
        void append(const column (&table)[N])
        {
            for (const column& c : table)
            {
                columns_.append(c);
            }
        }

        label size() const
        {
            return columns_.size();
        }

        //- Write the header lines naming the columns
        void writeHeader(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
