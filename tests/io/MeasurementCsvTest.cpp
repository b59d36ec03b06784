// The measurement table as CSV (io/scene/MeasurementCsv.h): the header names each column with
// its unit, a name with a comma or a quote is quoted as RFC 4180 says, an empty cell where a
// per-phase measurement was not placed, ED/ES in the event column; written through io/output
// (an existing file refused without overwrite, replaced with it).
#include "io/output/OutputError.h"
#include "io/scene/MeasurementCsv.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace phasecast;
namespace fs = std::filesystem;

TEST(MeasurementCsv, ColumnsWithUnitsQuotedNamesEmptyCellsAndEvents) {
    fusion::MeasurementPhaseTable table;
    table.names = {"LV", "septum, \"apex\""};
    table.kinds = {fusion::MeasurementKind::Distance, fusion::MeasurementKind::Angle};
    table.rows = {{0, 0.0, fusion::CardiacEvent::EndDiastole, {48.254, 31.5}},
                  {1, 0.05, fusion::CardiacEvent::None, {std::nullopt, 31.5}},
                  {2, 0.35, fusion::CardiacEvent::EndSystole, {33.0, 31.5}}};
    const std::string expected = "frame,phase,event,LV (mm),\"septum, \"\"apex\"\" (deg)\"\n"
                                 "0,0.0000,ED,48.25,31.50\n"
                                 "1,0.0500,,,31.50\n"
                                 "2,0.3500,ES,33.00,31.50\n";
    EXPECT_EQ(io::measurementTableCsv(table), expected);

    const fs::path file = test::scratchDir("measurement-csv") / "table.csv";
    io::writeMeasurementTableCsv(table, file, io::Overwrite::No);
    std::stringstream read;
    read << std::ifstream(file).rdbuf();
    EXPECT_EQ(read.str(), expected);
    EXPECT_THROW(io::writeMeasurementTableCsv(table, file, io::Overwrite::No), io::OutputError);
    table.rows.pop_back();
    io::writeMeasurementTableCsv(table, file, io::Overwrite::Yes);
    std::stringstream again;
    again << std::ifstream(file).rdbuf();
    EXPECT_EQ(again.str(), expected.substr(0, expected.rfind("2,0.35")));
}
