// Transfer functions: interpolation, table, presets, validation.
#include "fusion/TransferFunction.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast::fusion;

TEST(TransferFunction, InterpolatesAndClamps) {
    TransferFunction tf;
    tf.points = {{0.0, {0, 0, 0, 0}}, {100.0, {1, 0.5, 0, 1}}};
    EXPECT_NEAR(tf.evaluate(25.0).r, 0.25, 1e-12);
    EXPECT_NEAR(tf.evaluate(-5.0).a, 0.0, 1e-12);
    EXPECT_NEAR(tf.evaluate(500.0).g, 0.5, 1e-12);
    const auto table = tf.table();
    ASSERT_EQ(table.size(), std::size_t(TransferFunction::TableSize));
    EXPECT_NEAR(table.front().a, 0.0, 1e-6);
    EXPECT_NEAR(table.back().a, 1.0, 1e-6);
    EXPECT_NEAR(table[51].r, 51.0 / 255.0, 1e-6);
}

TEST(TransferFunction, PresetsAreValid) {
    for (const auto& name : TransferFunction::presetNames()) EXPECT_NO_THROW(TransferFunction::preset(name, -100, 900).validate()) << name;
    EXPECT_THROW(TransferFunction::preset("nope", 0, 1), std::invalid_argument);
}

TEST(TransferFunction, ValidationRejectsBadPoints) {
    TransferFunction tf;
    tf.points = {{0.0, {0, 0, 0, 0}}};
    EXPECT_THROW(tf.validate(), std::invalid_argument);
    tf.points = {{0.0, {0, 0, 0, 0}}, {1.0, {2, 0, 0, 0}}};
    EXPECT_THROW(tf.validate(), std::invalid_argument);
}

TEST(TransferFunction, WindowLevelMovesTheShapeLinearly) {
    const TransferFunction tf = TransferFunction::cardiacMr(100.0, 500.0);
    EXPECT_DOUBLE_EQ(tf.window(), 400.0);
    EXPECT_DOUBLE_EQ(tf.level(), 300.0);
    const TransferFunction w = tf.withWindow(200.0, 1000.0);
    EXPECT_DOUBLE_EQ(w.lo(), 900.0);
    EXPECT_DOUBLE_EQ(w.hi(), 1100.0);
    // The same colour and opacity at corresponding values: f(lo + x * window).
    for (double f : {0.1, 0.3, 0.55, 0.9}) {
        const glm::dvec4 a = tf.evaluate(100.0 + f * 400.0), b = w.evaluate(900.0 + f * 200.0);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-12) << f;
    }
}

TEST(TransferFunction, GrayscalePresetIsGreyAndTranslucent) {
    // MR shown as grey tissue: colour equal in r, g, b and rising with the value; air clear; no
    // value so opaque that the body surface hides the heart.
    const TransferFunction tf = TransferFunction::preset("grayscale", 0.0, 1000.0);
    EXPECT_EQ(tf.evaluate(100.0).a, 0.0);
    double lastGrey = -1.0;
    for (double v = 0.0; v <= 1000.0; v += 50.0) {
        const glm::dvec4 c = tf.evaluate(v);
        EXPECT_EQ(c.r, c.g);
        EXPECT_EQ(c.g, c.b);
        EXPECT_GE(c.r, lastGrey);
        EXPECT_LE(c.a, 0.6);
        lastGrey = c.r;
    }
    EXPECT_GT(tf.evaluate(800.0).a, tf.evaluate(500.0).a);
}

TEST(TransferFunction, MarchTableCorrectsOpacityForTheStep) {
    // The table the GPU march, the CPU reference and picking all read (one optical model):
    // opacity a per unitDistanceMm becomes 1 - (1 - a)^(step / unit) per step, times the layer's
    // opacity; colours are table()'s.
    TransferFunction tf;
    tf.points = {{0.0, {1.0, 0.5, 0.25, 0.0}}, {100.0, {1.0, 0.5, 0.25, 0.5}}};
    tf.unitDistanceMm = 2.0;
    const std::vector<glm::vec4> plain = tf.table();
    const std::vector<glm::vec4> unit = tf.marchTable(1.0, 2.0);  // one step is the unit distance
    const std::vector<glm::vec4> half = tf.marchTable(1.0, 1.0);
    const std::vector<glm::vec4> faded = tf.marchTable(0.5, 2.0);
    const std::vector<glm::vec4> opaque = tf.marchTable(4.0, 1.0);
    ASSERT_EQ(unit.size(), std::size_t(TransferFunction::TableSize));
    ASSERT_EQ(half.size(), unit.size());
    for (std::size_t i = 0; i < unit.size(); ++i) {
        SCOPED_TRACE(i);
        const double a = plain[i].a;
        EXPECT_EQ(glm::vec3(unit[i]), glm::vec3(plain[i])) << "colours untouched";
        EXPECT_NEAR(unit[i].a, a, 1e-6);
        EXPECT_NEAR(half[i].a, 1.0 - std::sqrt(1.0 - a), 1e-6);
        // Two half steps absorb what one whole step does.
        EXPECT_NEAR((1.0 - half[i].a) * (1.0 - half[i].a), 1.0 - unit[i].a, 1e-6);
        EXPECT_NEAR(faded[i].a, 0.5 * a, 1e-6) << "the layer's opacity scales a at one unit step";
        EXPECT_FLOAT_EQ(opaque[i].a, a > 0.25 ? 1.0f : float(1.0 - std::pow(1.0 - 4.0 * a, 0.5))) << "layer opacity clamps at 1";
    }
    EXPECT_EQ(unit.front().a, 0.0f) << "transparent stays transparent";
    EXPECT_NEAR(unit.back().a, 0.5, 1e-6);
    EXPECT_NEAR(half.back().a, 1.0 - std::sqrt(0.5), 1e-6);
}
