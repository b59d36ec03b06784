// Shared by the live tests: waiting for messages on a ring with a deadline, a loopback pair of
// phasecast's own sender and receiver, and a free TCP port for a peer program to listen on.
#pragma once

#include "io/igtl/IgtlBroadcaster.h"
#include "io/igtl/IgtlReceiver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace phasecast::test {

// Messages from `ring` until `count` have come or `deadline` passed.
inline std::vector<io::LiveMessage> takeMessages(io::LiveMessageRing& ring, std::size_t count, std::chrono::milliseconds deadline) {
    std::vector<io::LiveMessage> out;
    const auto until = std::chrono::steady_clock::now() + deadline;
    while (out.size() < count && std::chrono::steady_clock::now() < until)
        for (auto& m : ring.waitTake(std::chrono::milliseconds(20))) out.push_back(std::move(m));
    return out;
}

// A port nobody listens on now (bound to 0 and closed: the kernel does not hand it out again at once).
inline int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

// phasecast's sender on a free port and a receiver connected to it.
struct LoopbackPair {
    std::unique_ptr<io::IgtlBroadcaster> sender = std::make_unique<io::IgtlBroadcaster>(0);
    std::unique_ptr<io::IgtlReceiver> receiver;
    std::shared_ptr<io::LiveMessageRing> ring;

    explicit LoopbackPair(std::size_t capacity = 64, io::IgtlReceiverOptions options = {}) {
        receiver = io::IgtlReceiver::connect("127.0.0.1", sender->port(), options);
        ring = receiver->subscribe(capacity);
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (sender->peerCount() == 0 && std::chrono::steady_clock::now() < until) sender->accept(std::chrono::milliseconds(50));
    }
};

// Waits until `file` holds `text` (a child's output saying it is ready), up to `deadline`.
inline bool waitForText(const std::string& file, const std::string& text, std::chrono::milliseconds deadline) {
    const auto until = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < until) {
        std::ifstream in(file);
        const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (all.find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

}  // namespace phasecast::test
