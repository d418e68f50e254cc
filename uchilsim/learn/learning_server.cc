#include "uchilsim/learn/learning_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <new>

#include "common/config.h"

namespace uchile::sim {

namespace {

/// Writes all of `text` and a newline; false if the client is gone.
bool SendLine(int fd, std::string text) {
  text += '\n';
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

/// The peer hung up or the socket broke (without waiting).
bool HungUp(int fd) {
  pollfd p{fd, POLLRDHUP, 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  return (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) != 0;
}

}  // namespace

LearningServer::LearningServer(const LearningServerOptions& options) : options_(options) {
  if (options.max_clients < 1) throw ConfigError("--max-clients: must be at least 1");
  if (options.port < 0 || options.port > 65535) throw ConfigError("--port: must be in [0, 65535]");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(options.port));
  if (::inet_pton(AF_INET, options.address.c_str(), &address.sin_addr) != 1) {
    throw ConfigError("--address: '" + options.address + "' is not an IPv4 address");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw ConfigError(std::string("socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw ConfigError("--address/--port: cannot listen on " + options.address + ":" +
                      std::to_string(options.port) + ": " + why);
  }
  socklen_t length = sizeof address;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  void* shared =
      ::mmap(nullptr, sizeof(Counters), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw ConfigError(std::string("mmap: ") + std::strerror(errno));
  counters_ = new (shared) Counters();
}

LearningServer::~LearningServer() {
  for (const int pid : children_) ::kill(pid, SIGTERM);
  for (const int pid : children_) ::waitpid(pid, nullptr, 0);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (counters_) ::munmap(counters_, sizeof(Counters));
}

void LearningServer::Reap() {
  for (auto it = children_.begin(); it != children_.end();) {
    if (::waitpid(*it, nullptr, WNOHANG) == *it) {
      --counters_->active;
      it = children_.erase(it);
    } else {
      ++it;
    }
  }
}

void LearningServer::Run() {
  const pid_t server = ::getpid();
  while (!stop_) {
    Reap();
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    Reap();
    if (counters_->active >= options_.max_clients) {
      ++counters_->refused;
      SendLine(fd,
               ErrorReply(YAML::Node(), {"busy", "connection",
                                         "all " + std::to_string(options_.max_clients) +
                                             " simulator instances are in use; try again later"}));
      ::close(fd);
      continue;
    }
    ++counters_->active;
    ++counters_->served;
    const pid_t pid = ::fork();
    if (pid == 0) {
      // The session's process: dies with the server, serves one client, exits.
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != server) ::_exit(0);
      ::close(listen_fd_);
      children_.clear();
      Serve(fd);
      ::close(fd);
      ::_exit(0);
    }
    ::close(fd);
    if (pid < 0) {
      --counters_->active;
      continue;
    }
    children_.push_back(pid);
  }
}

void LearningServer::Serve(int fd) {
  std::unique_ptr<LearningSession> session;
  try {
    session = std::make_unique<LearningSession>(options_.root, options_.model, options_.limits);
  } catch (const std::exception& e) {
    SendLine(fd, ErrorReply(YAML::Node(), {"internal", "session", e.what()}));
    return;
  }
  const auto cancelled = [&] { return stop_.load() || HungUp(fd); };
  const auto status = [&](JsonWriter& out) {
    out.Key("sessions")
        .Value(counters_->active.load())
        .Key("max_sessions")
        .Value(options_.max_clients);
    out.Key("sessions_served")
        .Value(counters_->served.load())
        .Key("refused")
        .Value(counters_->refused.load());
  };
  const std::size_t limit = options_.limits.max_request_bytes;
  std::string buffer;
  bool skipping = false;  // inside an oversized line, answered already
  char chunk[8192];
  while (!stop_) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 200) == 0) continue;
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // hung up
    buffer.append(chunk, static_cast<std::size_t>(n));
    std::size_t start = 0;
    for (std::size_t end; (end = buffer.find('\n', start)) != std::string::npos; start = end + 1) {
      if (skipping) {
        skipping = false;
        continue;
      }
      std::string line = buffer.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      const std::string reply = session->Handle(line, cancelled, status);
      if (reply.empty()) return;  // cancelled: the client is gone
      if (!SendLine(fd, reply)) return;
      if (session->closing()) return;
    }
    buffer.erase(0, start);
    if (!skipping && buffer.size() > limit) {
      if (!SendLine(fd, ErrorReply(YAML::Node(), {"too_large", "request",
                                                  "a line longer than " + std::to_string(limit) +
                                                      " bytes; skipped up to its newline"}))) {
        return;
      }
      skipping = true;
      buffer.clear();
    } else if (skipping) {
      buffer.clear();
    }
  }
}

}  // namespace uchile::sim
