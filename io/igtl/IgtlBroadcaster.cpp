#include "io/igtl/IgtlBroadcaster.h"

#include <igtlClientSocket.h>
#include <igtlServerSocket.h>

#include <stdexcept>
#include <string>

namespace phasecast::io {

struct IgtlBroadcaster::Sockets {
    igtl::ServerSocket::Pointer server = igtl::ServerSocket::New();
    std::vector<igtl::ClientSocket::Pointer> peers;
};

IgtlBroadcaster::IgtlBroadcaster(int port, std::chrono::milliseconds sendLimit)
    : sockets_(std::make_unique<Sockets>()), sendLimit_(sendLimit) {
    if (sockets_->server->CreateServer(port) < 0) throw std::runtime_error("cannot listen on port " + std::to_string(port));
    port_ = sockets_->server->GetServerPort();
}

IgtlBroadcaster::~IgtlBroadcaster() {
    closeAll();
    sockets_->server->CloseSocket();
}

std::size_t IgtlBroadcaster::peerCount() const { return sockets_->peers.size(); }

void IgtlBroadcaster::accept(std::chrono::milliseconds wait) {
    // WaitForConnection(0) would block for ever: wait at least a millisecond.
    unsigned long ms = std::max<long>(1, long(wait.count()));
    for (;;) {
        igtl::ClientSocket::Pointer peer = sockets_->server->WaitForConnection(ms);
        if (peer.IsNull()) return;
        peer->SetSendTimeout(int(sendLimit_.count()));
        sockets_->peers.push_back(peer);
        ms = 1;
    }
}

std::size_t IgtlBroadcaster::send(const IgtlPacked& message) {
    auto& peers = sockets_->peers;
    for (auto it = peers.begin(); it != peers.end();) {
        if ((*it)->Send(message.bytes.data(), int(message.bytes.size())) == 1) {
            bytesSent_ += message.bytes.size();
            ++it;
        } else {
            (*it)->CloseSocket();
            it = peers.erase(it);
            ++dropped_;
        }
    }
    return peers.size();
}

void IgtlBroadcaster::closeAll() {
    for (auto& peer : sockets_->peers) peer->CloseSocket();
    sockets_->peers.clear();
}

}  // namespace phasecast::io
