// Transfer-function files: written and read back exactly, errors at their JSON path; and the
// presets' windows come from the data's histogram (the 1st and 99.5th percentiles for cardiac MR).
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/scene/TransferFunctionFile.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;
namespace fs = std::filesystem;

namespace {

// A float volume holding the values 0, 1, ..., n-1 once each, in a scrambled order.
VolumeSequence rampVolume(int n) {
    VolumeSequence s;
    s.geometry.dims = {n, 1, 1};
    s.scalarType = ScalarType::Float32;
    auto data = std::make_shared<std::vector<std::byte>>(std::size_t(n) * sizeof(float));
    auto* v = reinterpret_cast<float*>(data->data());
    for (int i = 0; i < n; ++i) v[i] = float((i * 7919) % n);
    s.frames = {data};
    s.setEvenPhases();
    return s;
}

}  // namespace

TEST(TransferFunctionFile, RoundTripIsExact) {
    const fs::path dir = test::scratchDir("tf-file");
    TransferFunction tf = TransferFunction::cardiacMr(-12.5, 1234.567890123);
    tf.unitDistanceMm = 1.37;
    io::writeTransferFunctionFile(tf, dir / "mine.tf.json");
    const TransferFunction back = io::readTransferFunctionFile(dir / "mine.tf.json");
    ASSERT_EQ(back.points.size(), tf.points.size());
    for (std::size_t i = 0; i < tf.points.size(); ++i) {
        EXPECT_EQ(back.points[i].value, tf.points[i].value);
        EXPECT_EQ(back.points[i].rgba, tf.points[i].rgba);
    }
    EXPECT_EQ(back.unitDistanceMm, 1.37);
    EXPECT_THROW(io::writeTransferFunctionFile(tf, dir / "mine.tf.json", io::Overwrite::No), io::OutputError);
}

TEST(TransferFunctionFile, ErrorsPointAtTheField) {
    const fs::path dir = test::scratchDir("tf-file-errors");
    struct Case { std::string text, field, says; };
    const std::vector<Case> cases = {
        {R"({"points": [{"value": 0, "rgba": [0, 0, 0, 0]}]})", "/points", "at least two"},
        {R"({"points": [{"value": 5, "rgba": [0, 0, 0, 0]}, {"value": 1, "rgba": [1, 1, 1, 1]}]})", "/points/1/value", "ascending"},
        {R"({"points": [{"value": 0, "rgba": [0, 0, 0, 0]}, {"value": 1, "rgba": [1, 2, 1, 1]}]})", "/points/1/rgba/1", "[0,1]"},
        {R"({"format": "phasecast-scene", "points": []})", "/format", "phasecast-transfer-function"},
        {R"({"version": 9, "points": []})", "/version", "integer"},
        {R"({"points": [{"value": 0, "rgba": [0, 0, 0, 0]}, {"value": 1, "rgba": [1, 1, 1, 1]}], "colour": 1})", "/colour", "unknown key"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const fs::path file = dir / ("bad" + std::to_string(i) + ".json");
        test::writeText(file, cases[i].text);
        try {
            io::readTransferFunctionFile(file);
            ADD_FAILURE() << cases[i].text << ": no error";
        } catch (const io::InputError& e) {
            EXPECT_EQ(e.field(), cases[i].field) << cases[i].text << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(cases[i].says), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(io::readTransferFunctionFile(dir / "absent.json"), io::InputError);
}

TEST(TransferFunctionPresets, CardiacWindowIsTheHistogramsPercentiles) {
    const VolumeSequence s = rampVolume(2001);  // values 0..2000: the p-th percentile is 2000 p
    const auto [lo, hi] = presetWindow("cardiac-mr", s);
    EXPECT_NEAR(lo, 20.0, 1.0);
    EXPECT_NEAR(hi, 1990.0, 1.0);
    const TransferFunction tf = presetForData("cardiac-mr", s);
    EXPECT_DOUBLE_EQ(tf.lo(), lo);
    EXPECT_DOUBLE_EQ(tf.hi(), hi);
    const auto [ulo, uhi] = presetWindow("ultrasound", s);
    EXPECT_NEAR(ulo, 10.0, 1.0);
    EXPECT_NEAR(uhi, 1990.0, 1.0);
}
