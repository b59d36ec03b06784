// Transfer functions: interpolation, table, presets, validation.
#include "fusion/TransferFunction.h"

#include <gtest/gtest.h>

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
