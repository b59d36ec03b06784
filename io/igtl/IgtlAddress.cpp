#include "io/igtl/IgtlAddress.h"

#include "io/InputError.h"

#include <charconv>

namespace phasecast::io {

bool isIgtlSource(const std::string& source) { return source.rfind("igtl://", 0) == 0; }

IgtlAddress parseIgtlAddress(const std::string& source, const std::filesystem::path& file, const std::string& field) {
    const auto bad = [&](const std::string& what) {
        return InputError(file, field, "'" + source.substr(0, 80) + "': " + what + " (expected igtl://HOST:PORT/DEVICE)");
    };
    if (!isIgtlSource(source)) throw bad("not an igtl:// address");
    const std::string rest = source.substr(7);
    const std::size_t slash = rest.find('/');
    const std::string hostPort = rest.substr(0, slash);
    IgtlAddress a;
    if (slash != std::string::npos) a.device = rest.substr(slash + 1);
    if (a.device.size() > 20) throw bad("an OpenIGTLink device name has at most 20 characters");
    const std::size_t colon = hostPort.rfind(':');
    a.host = hostPort.substr(0, colon);
    if (a.host.empty()) throw bad("no host");
    if (colon != std::string::npos) {
        const std::string port = hostPort.substr(colon + 1);
        const auto [p, ec] = std::from_chars(port.data(), port.data() + port.size(), a.port);
        if (port.empty() || ec != std::errc() || p != port.data() + port.size() || a.port < 1 || a.port > 65535)
            throw bad("the port is not a number from 1 to 65535");
    }
    return a;
}

}  // namespace phasecast::io
