// A small GL program for the sanitized build's own checks (tests/sanitize/CMakeLists.txt): it makes
// a headless context and compiles and links the ray-march compute program (the work through
// which Mesa writes its shader cache), then, given `leak`, leaks one block from our own code.
// LeakSanitizer must report that block, with this file's function in its stack, and nothing else.
#include "render/GlContext.h"
#include "render/gl/Program.h"

#include <cstdio>
#include <cstring>
#include <new>

namespace {

// A pointer kept only in a volatile local that is overwritten: nothing reaches the block at exit.
[[gnu::noinline]] void deliberateLeakOfCanary() {
    char* volatile block = new char[4242];
    std::memset(block, 1, 4242);
    block = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
    const bool leak = argc > 1 && std::strcmp(argv[1], "leak") == 0;
    auto context = phasecast::render::HeadlessContext::create();
    auto program = phasecast::render::gl::Program::buildCompute("raycast.comp", {});
    std::printf("leak canary: %s, program %u\n", context->description().c_str(), program.id());
    if (leak) deliberateLeakOfCanary();
    return 0;
}
