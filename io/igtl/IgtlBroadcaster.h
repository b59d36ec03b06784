// The sending side of a server, as PLUS Server is one: peers connect to a port and every
// message goes to all of them. A peer that cannot take a message within the send limit (it
// stalled, or left) is dropped; the others go on. Used from one thread (phasecast replay).
#pragma once

#include "io/igtl/IgtlSend.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

namespace igtl {
class ServerSocket;
class ClientSocket;
}

namespace phasecast::io {

class IgtlBroadcaster {
public:
    // Listens on `port` (0: a free one, see port()); throws std::runtime_error when it cannot.
    explicit IgtlBroadcaster(int port, std::chrono::milliseconds sendLimit = std::chrono::milliseconds(2000));
    ~IgtlBroadcaster();
    IgtlBroadcaster(const IgtlBroadcaster&) = delete;
    IgtlBroadcaster& operator=(const IgtlBroadcaster&) = delete;

    int port() const { return port_; }
    // Takes the peers waiting to connect, waiting up to `wait` for the first of them.
    void accept(std::chrono::milliseconds wait);
    std::size_t peerCount() const;
    // Sends to every peer; returns how many took it.
    std::size_t send(const IgtlPacked& message);
    void closeAll();

    std::uint64_t bytesSent() const { return bytesSent_; }
    std::uint64_t peersDropped() const { return dropped_; }

private:
    struct Sockets;
    std::unique_ptr<Sockets> sockets_;
    int port_ = 0;
    std::chrono::milliseconds sendLimit_;
    std::uint64_t bytesSent_ = 0, dropped_ = 0;
};

}  // namespace phasecast::io
