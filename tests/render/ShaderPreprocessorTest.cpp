// The #include expander and its line map, without GL.
#include "render/ShaderPreprocessor.h"
#include "render/ShaderSources.h"

#include <gtest/gtest.h>

#include <map>

using namespace phasecast::render;

namespace {
ShaderLoader fromMap(std::map<std::string, std::string> files) {
    return [files](const std::string& name) -> std::optional<std::string> {
        auto it = files.find(name);
        if (it == files.end()) return std::nullopt;
        return it->second;
    };
}
}  // namespace

TEST(ShaderPreprocessor, ExpandsIncludesOnceAndMapsLines) {
    const auto load = fromMap({{"main.frag", "a\n#include \"lib.glsl\"\nb\n#include \"lib.glsl\"\nc\n"},
                               {"lib.glsl", "#pragma once\nlibline\n"}});
    const ExpandedShader s = expandShader("main.frag", load, {"FOO 1"}, "#version 450 core");
    EXPECT_EQ(s.text, "#version 450 core\n#define FOO 1\na\n\nlibline\nb\nc\n");
    ASSERT_EQ(s.origin.size(), 7u);
    EXPECT_EQ(s.origin[4], std::make_pair(std::string("lib.glsl"), 2));  // "libline"
    EXPECT_EQ(s.origin[5], std::make_pair(std::string("main.frag"), 3)); // "b"
}

TEST(ShaderPreprocessor, MapsMesaAndNvidiaLogsToFileAndLine) {
    const auto load = fromMap({{"main.frag", "x\n#include \"lib.glsl\"\n"}, {"lib.glsl", "bad\n"}});
    const ExpandedShader s = expandShader("main.frag", load, {});
    // Output line 3 is lib.glsl:1.
    EXPECT_EQ(s.mapLog("0:3(5): error: syntax error"), "lib.glsl:1:5: error: syntax error\n");
    EXPECT_EQ(s.mapLog("0(3) : error C0000: syntax error"), "lib.glsl:1 : error C0000: syntax error\n");
}

TEST(ShaderPreprocessor, MissingIncludeNamesTheIncludingFileAndLine) {
    const auto load = fromMap({{"main.frag", "x\ny\n#include \"nope.glsl\"\n"}});
    try {
        expandShader("main.frag", load, {});
        FAIL() << "expected ShaderError";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("main.frag:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nope.glsl"), std::string::npos) << e.what();
    }
}

TEST(ShaderPreprocessor, IncludeCycleIsAnError) {
    const auto load = fromMap({{"a.glsl", "#include \"b.glsl\"\n"}, {"b.glsl", "#include \"a.glsl\"\n"}});
    EXPECT_THROW(expandShader("a.glsl", load, {}), ShaderError);
}

TEST(ShaderSources, EveryShippedShaderIsEmbeddedAndExpands) {
    const auto& sources = embeddedShaderSources();
    ASSERT_TRUE(sources.count("raycast.comp"));
    for (const auto& [name, text] : sources) EXPECT_NO_THROW(expandShader(name, loadShaderSource, {})) << name;
}

TEST(ShaderSources, TheColourMapTableIsMadeFromFusionsTable) {
    // The GPU names the maps by the table's indices (fusion::ColorMap), as the shaders'
    // colourMap() reads them.
    const std::optional<std::string> table = loadShaderSource(ColourMapTableName);
    ASSERT_TRUE(table);
    EXPECT_NE(table->find("#define PC_COLOUR_MAPS 3\n"), std::string::npos) << *table;
    EXPECT_NE(table->find("#define PC_COLOUR_MAP_GRAY 0\n"), std::string::npos) << *table;
    EXPECT_NE(table->find("#define PC_COLOUR_MAP_HOT 1\n"), std::string::npos) << *table;
    EXPECT_NE(table->find("#define PC_COLOUR_MAP_COOL 2\n"), std::string::npos) << *table;
    for (const char* shader : {"raycast/planes.glsl", "reslice.comp"}) {
        const ExpandedShader expanded = expandShader(shader, loadShaderSource, {});
        EXPECT_NE(expanded.text.find("#define PC_COLOUR_MAP_HOT 1"), std::string::npos) << shader;
        EXPECT_NE(expanded.text.find("vec3 colourMap(int map, float g)"), std::string::npos) << shader;
    }
}
