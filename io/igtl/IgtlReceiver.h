// A live OpenIGTLink input: a producer thread per connection that decodes messages
// (io/igtl/IgtlReceive.h) into the bounded rings of its subscribers (fusion/LiveRing.h). A
// subscriber (the render loop, a recorder) takes what is there without waiting; a slow one loses
// its oldest messages, counted. Nobody waits on the network but the producer.
//
// As a client it connects to a server (PLUS Server, a scanner) and reconnects with back-off
// (doubling from 0.1 s to 5 s) whenever the connection fails or is dropped. As a server it
// listens on a port and takes up to four peers at once. A connection is dropped when the stream
// cannot be resynchronized (garbage, an oversized or truncated message), when a peer stalls
// inside a message for longer than the stall limit, or after eight bad messages in a row.
#pragma once

#include "fusion/LiveRing.h"
#include "io/igtl/IgtlReceive.h"
#include "io/igtl/LiveMessage.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace phasecast::io {

using LiveMessageRing = fusion::LiveRing<LiveMessage>;

// What the status line says about a stream, at one moment.
struct LiveStreamStatus {
    bool connected = false;
    int peers = 0;                  // connected peers (a client: 0 or 1)
    std::uint64_t connections = 0;  // connections made so far (reconnects: connections - 1)
    std::uint64_t messages = 0, images = 0, transforms = 0, sensors = 0, other = 0;
    std::uint64_t dropped = 0;      // messages the subscribers' rings dropped (oldest first)
    std::uint64_t problems[9] = {};  // per IgtlProblem (index: the enum's value)
    double imageRateHz = 0.0;        // images received per second over the last two seconds
    std::string lastProblem;         // the latest fault, for the status line
};
// One line: "connected, 29.8 fps, 0 dropped, 2 bad CRC, ...".
std::string describeLiveStatus(const LiveStreamStatus& s);

struct IgtlReceiverOptions {
    IgtlLimits limits;
    std::chrono::milliseconds stallLimit{2000};  // silence inside a message before it is dropped
    std::chrono::milliseconds backoffMin{100}, backoffMax{5000};
};

class IgtlReceiver {
public:
    // A client of host:port. Returns at once; the thread connects (and reconnects).
    static std::unique_ptr<IgtlReceiver> connect(const std::string& host, int port, IgtlReceiverOptions options = {});
    // A server on `port` (0: a free port, see port()). Throws std::runtime_error when it cannot listen.
    static std::unique_ptr<IgtlReceiver> listen(int port, IgtlReceiverOptions options = {});
    ~IgtlReceiver();  // stops the threads and closes every connection
    IgtlReceiver(const IgtlReceiver&) = delete;
    IgtlReceiver& operator=(const IgtlReceiver&) = delete;

    // Which messages a ring takes: images are large and few, the rest small and many (an ECG
    // comes a sample at a time), so a consumer that must keep both bounds them apart.
    enum class Kinds { All, Images, NotImages };
    // A new ring of `capacity` messages that gets every message of those kinds from now on
    // (from `device` only, when given).
    std::shared_ptr<LiveMessageRing> subscribe(std::size_t capacity, std::string device = {}, Kinds kinds = Kinds::All);

    LiveStreamStatus status() const;
    int port() const { return port_; }

    struct Impl;

private:
    IgtlReceiver() = default;
    std::unique_ptr<Impl> impl_;
    int port_ = 0;
};

}  // namespace phasecast::io
