#include "io/igtl/IgtlReceiver.h"

#include <igtlClientSocket.h>
#include <igtlServerSocket.h>

#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include <poll.h>

namespace phasecast::io {

namespace {

// The socket's descriptor, which the library keeps protected: to poll for readable data (so
// that the thread can stop between messages) without a read that could split one.
struct SocketDescriptor : igtl::Socket {
    static int of(igtl::Socket& s) { return s.*(&SocketDescriptor::m_SocketDescriptor); }
};

constexpr int MaxPeers = 4;
constexpr int MaxBadInARow = 8;
constexpr auto PollStep = std::chrono::milliseconds(50);

}  // namespace

struct IgtlReceiver::Impl {
    struct Subscriber {
        std::shared_ptr<LiveMessageRing> ring;
        std::string device;
        Kinds kinds = Kinds::All;
        bool takes(const LiveMessage& m) const {
            const bool image = m.type == "IMAGE";
            return (device.empty() || device == m.device) && (kinds == Kinds::All || (kinds == Kinds::Images) == image);
        }
    };
    struct Peer {
        std::thread thread;
        std::shared_ptr<std::atomic<bool>> done = std::make_shared<std::atomic<bool>>(false);
    };

    IgtlReceiverOptions options;
    std::atomic<bool> stop{false};
    mutable std::mutex mutex;  // subscribers, counters, imageTimes
    std::vector<Subscriber> subscribers;
    LiveStreamStatus counters;
    std::deque<double> imageTimes;
    std::thread main;
    std::vector<Peer> peers;
    igtl::ServerSocket::Pointer server;
    std::string host;
    int port = 0;

    // Sleeps up to `d`, in small steps; false when asked to stop meanwhile.
    bool pause(std::chrono::milliseconds d) {
        for (auto left = d; left.count() > 0 && !stop; left -= PollStep) std::this_thread::sleep_for(std::min(left, PollStep));
        return !stop;
    }

    void deliver(LiveMessage&& m) {
        std::lock_guard lock(mutex);
        ++counters.messages;
        if (m.type == "IMAGE") {
            ++counters.images;
            imageTimes.push_back(m.receivedSeconds);
            while (imageTimes.size() > 1 && imageTimes.back() - imageTimes.front() > 2.0) imageTimes.pop_front();
        } else if (m.type == "SENSOR") {
            ++counters.sensors;
        } else if (std::holds_alternative<LiveTransforms>(m.content)) {
            counters.transforms += std::get<LiveTransforms>(m.content).transforms.size();
        } else {
            ++counters.other;
        }
        for (Subscriber& s : subscribers)
            if (s.takes(m)) s.ring->push(m);
    }

    void note(const IgtlRead& r) {
        std::lock_guard lock(mutex);
        ++counters.problems[int(r.problem)];
        if (r.problem != IgtlProblem::Ignored) counters.lastProblem = std::string(igtlProblemName(r.problem)) + ": " + r.detail;
    }

    void setConnected(int delta) {
        std::lock_guard lock(mutex);
        counters.peers += delta;
        if (delta > 0) ++counters.connections;
        counters.connected = counters.peers > 0;
    }

    // Reads messages until the connection is lost, the stream breaks or we are asked to stop.
    void serve(igtl::Socket& socket) {
        socket.SetReceiveTimeout(int(options.stallLimit.count()));
        pollfd p{SocketDescriptor::of(socket), POLLIN, 0};
        int badInARow = 0;
        while (!stop) {
            p.revents = 0;
            const int ready = ::poll(&p, 1, int(PollStep.count()));
            if (ready < 0 && errno == EINTR) continue;
            if (ready < 0) break;
            if (ready == 0) continue;
            IgtlRead r = readIgtlMessage(socket, options.limits);
            if (r.message) {
                badInARow = 0;
                deliver(std::move(*r.message));
                continue;
            }
            note(r);
            if (!igtlStreamFramed(r.problem)) break;
            if (r.problem != IgtlProblem::Ignored && ++badInARow >= MaxBadInARow) {
                std::lock_guard lock(mutex);
                counters.lastProblem = std::to_string(MaxBadInARow) + " bad messages in a row: connection dropped";
                break;
            }
        }
        socket.CloseSocket();
    }

    void clientLoop() {
        auto backoff = options.backoffMin;
        while (!stop) {
            igtl::ClientSocket::Pointer socket = igtl::ClientSocket::New();
            if (socket->ConnectToServer(host.c_str(), port) != 0) {
                {
                    std::lock_guard lock(mutex);
                    counters.lastProblem = "cannot connect to " + host + ":" + std::to_string(port) + "; retrying in " +
                                           std::to_string(backoff.count()) + " ms";
                }
                if (!pause(backoff)) break;
                backoff = std::min(backoff * 2, options.backoffMax);
                continue;
            }
            backoff = options.backoffMin;
            setConnected(+1);
            serve(*socket);
            setConnected(-1);
            if (!pause(options.backoffMin)) break;
        }
    }

    void serverLoop() {
        while (!stop) {
            // Join the peers that are done, so that a peer reconnecting all day costs nothing.
            for (auto it = peers.begin(); it != peers.end();) {
                if (*it->done) {
                    it->thread.join();
                    it = peers.erase(it);
                } else {
                    ++it;
                }
            }
            igtl::ClientSocket::Pointer socket = server->WaitForConnection(PollStep.count());
            if (socket.IsNull()) continue;
            if (peers.size() >= MaxPeers) {
                socket->CloseSocket();
                std::lock_guard lock(mutex);
                counters.lastProblem = "a peer refused: " + std::to_string(MaxPeers) + " are connected";
                continue;
            }
            Peer peer;
            peer.thread = std::thread([this, socket, done = peer.done]() mutable {
                setConnected(+1);
                serve(*socket);
                setConnected(-1);
                *done = true;
            });
            peers.push_back(std::move(peer));
        }
        for (Peer& p : peers) p.thread.join();
        server->CloseSocket();
    }
};

std::unique_ptr<IgtlReceiver> IgtlReceiver::connect(const std::string& host, int port, IgtlReceiverOptions options) {
    std::unique_ptr<IgtlReceiver> r(new IgtlReceiver);
    r->impl_ = std::make_unique<Impl>();
    r->impl_->options = options;
    r->impl_->host = host;
    r->impl_->port = r->port_ = port;
    r->impl_->main = std::thread([impl = r->impl_.get()] { impl->clientLoop(); });
    return r;
}

std::unique_ptr<IgtlReceiver> IgtlReceiver::listen(int port, IgtlReceiverOptions options) {
    std::unique_ptr<IgtlReceiver> r(new IgtlReceiver);
    r->impl_ = std::make_unique<Impl>();
    r->impl_->options = options;
    r->impl_->server = igtl::ServerSocket::New();
    if (r->impl_->server->CreateServer(port) < 0) throw std::runtime_error("cannot listen on port " + std::to_string(port));
    r->impl_->port = r->port_ = r->impl_->server->GetServerPort();
    r->impl_->main = std::thread([impl = r->impl_.get()] { impl->serverLoop(); });
    return r;
}

IgtlReceiver::~IgtlReceiver() {
    if (!impl_) return;
    impl_->stop = true;
    if (impl_->main.joinable()) impl_->main.join();
}

std::shared_ptr<LiveMessageRing> IgtlReceiver::subscribe(std::size_t capacity, std::string device, Kinds kinds) {
    auto ring = std::make_shared<LiveMessageRing>(capacity);
    std::lock_guard lock(impl_->mutex);
    impl_->subscribers.push_back({ring, std::move(device), kinds});
    return ring;
}

LiveStreamStatus IgtlReceiver::status() const {
    std::lock_guard lock(impl_->mutex);
    LiveStreamStatus s = impl_->counters;
    const auto& t = impl_->imageTimes;
    // The rate over the recent window, and none once images have stopped coming.
    if (t.size() >= 2 && liveClockSeconds() - t.back() < 1.0) s.imageRateHz = double(t.size() - 1) / (t.back() - t.front());
    for (const auto& sub : impl_->subscribers) s.dropped += sub.ring->dropped();
    return s;
}

std::string describeLiveStatus(const LiveStreamStatus& s) {
    char line[256];
    std::snprintf(line, sizeof line, "%s, %.1f fps, %llu images, %llu transforms, %llu dropped", s.connected ? "connected" : "not connected",
                  s.imageRateHz, (unsigned long long)s.images, (unsigned long long)s.transforms, (unsigned long long)s.dropped);
    std::string out = line;
    if (s.connections > 1) out += ", " + std::to_string(s.connections - 1) + " reconnects";
    for (int p = int(IgtlProblem::BadCrc); p <= int(IgtlProblem::Truncated); ++p)
        if (s.problems[p]) out += ", " + std::to_string(s.problems[p]) + " " + igtlProblemName(IgtlProblem(p));
    if (!s.connected && !s.lastProblem.empty()) out += " (" + s.lastProblem + ")";
    return out;
}

}  // namespace phasecast::io
