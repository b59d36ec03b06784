// Reading one OpenIGTLink message from a socket through Debian's libopenigtlink (protocol 2),
// with every size bounded before anything is allocated: the header's body size against the
// limit, then each type's body layout (an IMAGE's dimensions, scalar type and sub-volume, a
// STRING's or SENSOR's length) against the bytes that came, before the library unpacks them
// (the library itself trusts them: an IMAGE header claiming more pixels than its body holds
// would be read past its end). The CRC is checked on every message.
//
// The outcome says whether the stream is still framed: a bad CRC or a malformed body was read
// whole and is skipped (the next message follows); a garbage or oversized header, a truncated
// message or a closed peer leaves nothing to resynchronize on, and the connection is dropped.
#pragma once

#include "io/igtl/LiveMessage.h"

#include <cstdint>
#include <optional>
#include <string>

namespace igtl {
class Socket;
}

namespace phasecast::io {

struct IgtlLimits {
    std::uint64_t maxMessageBytes = 256ull << 20;  // largest body accepted (a 512^3 uint16 volume)
};

enum class IgtlProblem {
    None,         // a message was decoded
    Ignored,      // a type phasecast does not use (skipped whole)
    BadCrc,       // the CRC did not match (skipped whole)
    Malformed,    // the body contradicts its own header or type (skipped whole)
    Unsupported,  // a layout phasecast does not take: a sub-volume, a scalar type (skipped whole)
    Garbage,      // not an OpenIGTLink header: the stream is lost
    Oversized,    // a body over IgtlLimits::maxMessageBytes: refused before reading it
    Truncated,    // the peer stopped or stalled inside a message
    Closed,       // the peer closed the connection between messages
};
const char* igtlProblemName(IgtlProblem problem);
// Whether the connection can go on after this outcome.
bool igtlStreamFramed(IgtlProblem problem);

struct IgtlRead {
    IgtlProblem problem = IgtlProblem::None;
    std::string detail;                  // what was wrong, for the status line
    std::optional<LiveMessage> message;  // when problem is None
};

// Blocks until a whole message has come (the caller polls for readable data first, and sets the
// socket's receive timeout: a stall inside a message reads as Truncated).
IgtlRead readIgtlMessage(igtl::Socket& socket, const IgtlLimits& limits);

}  // namespace phasecast::io
