// A minimal blocking HTTP/1.1 client over a POSIX socket, for tests that talk to a real
// `repose serve` process on 127.0.0.1. One request per connection unless a KeepAlive is used.
// Reads Content-Length bodies (what the server always sends). Not thread-safe per object.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace repose::testing {

struct HttpReply {
  int status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
};

class HttpConnection {
 public:
  // Waits at most receive_timeout_s for each read of an answer.
  explicit HttpConnection(std::uint16_t port, int receive_timeout_s = 30) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw std::runtime_error("socket failed");
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error("connect to port " + std::to_string(port) + " failed");
    }
    int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    timeval tv{receive_timeout_s, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~HttpConnection() {
    if (fd_ >= 0) ::close(fd_);
  }
  HttpConnection(const HttpConnection&) = delete;
  HttpConnection& operator=(const HttpConnection&) = delete;

  HttpReply request(const std::string& method, const std::string& target,
                    const std::string& body = {},
                    const std::map<std::string, std::string>& headers = {}) {
    std::string msg = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n";
    for (const auto& [k, v] : headers) msg += k + ": " + v + "\r\n";
    if (!body.empty() || method == "POST") {
      msg += "Content-Length: " + std::to_string(body.size()) + "\r\n";
    }
    msg += "\r\n";
    msg += body;
    send_all(msg);
    return read_reply(method == "HEAD");
  }

  // Sends these bytes as they are (a malformed request, say) and reads the answer.
  HttpReply raw(const std::string& bytes) {
    send_all(bytes);
    return read_reply();
  }
  // The two halves of raw(), for a test that acts between sending and reading.
  void send(const std::string& bytes) { send_all(bytes); }
  HttpReply read() { return read_reply(); }

  // Sends only the head of a request announcing `length` body bytes, then reads the answer.
  HttpReply request_head_only(const std::string& method, const std::string& target,
                              std::size_t length) {
    send_all(method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: " +
             std::to_string(length) + "\r\n\r\n");
    return read_reply();
  }

 private:
  void send_all(const std::string& data) {
    std::size_t sent = 0;
    while (sent < data.size()) {
      const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) throw std::runtime_error("send failed");
      sent += static_cast<std::size_t>(n);
    }
  }

  bool fill() {
    char chunk[65536];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }

  // `head_only`: the answer to a HEAD, whose Content-Length announces no body on the wire.
  HttpReply read_reply(bool head_only = false) {
    std::size_t end;
    while ((end = buffer_.find("\r\n\r\n")) == std::string::npos) {
      if (!fill()) throw std::runtime_error("connection closed before a reply");
    }
    HttpReply reply;
    const std::string head = buffer_.substr(0, end);
    buffer_.erase(0, end + 4);
    std::size_t line_end = head.find("\r\n");
    const std::string status_line = head.substr(0, line_end);
    reply.status = std::stoi(status_line.substr(status_line.find(' ') + 1, 3));
    while (line_end != std::string::npos) {
      const std::size_t next = head.find("\r\n", line_end + 2);
      const std::string line = head.substr(line_end + 2, next - line_end - 2);
      line_end = next;
      const std::size_t colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string name = line.substr(0, colon);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      reply.headers[name] = value;
    }
    const std::size_t length = !head_only && reply.headers.count("content-length")
                                   ? std::stoul(reply.headers["content-length"])
                                   : 0;
    while (buffer_.size() < length) {
      if (!fill()) throw std::runtime_error("connection closed inside a body");
    }
    reply.body = buffer_.substr(0, length);
    buffer_.erase(0, length);
    return reply;
  }

  int fd_ = -1;
  std::string buffer_;
};

// One request on a fresh connection.
inline HttpReply http(std::uint16_t port, const std::string& method, const std::string& target,
                      const std::string& body = {},
                      const std::map<std::string, std::string>& headers = {}) {
  HttpConnection c(port);
  return c.request(method, target, body, headers);
}

}  // namespace repose::testing
