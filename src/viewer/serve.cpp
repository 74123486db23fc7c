// `phong3ds view --serve`: the page and the model over HTTP on the loopback interface only.
// One request at a time, GET only, the request line and headers capped at 8 KB and 10 s, so
// a stalled or oversized client cannot hold or grow the process.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "viewer/viewer.h"

namespace p3ds::viewer {

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

bool sendAll(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

void respond(int fd, int status, const char* reason, const char* type, std::string_view body,
             bool head_only = false) {
  std::string h = "HTTP/1.0 " + std::to_string(status) + " " + reason + "\r\nContent-Type: " + type +
                  "\r\nContent-Length: " + std::to_string(body.size()) +
                  "\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n";
  if (status == 405) h += "Allow: GET, HEAD\r\n";
  h += "\r\n";
  if (sendAll(fd, h.data(), h.size()) && !head_only) sendAll(fd, body.data(), body.size());
}

void handle(int fd, const std::string& page, const ViewerModel& model) {
  timeval tv{10, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  std::string req;
  char buf[2048];
  while (req.find("\r\n\r\n") == std::string::npos && req.find("\n\n") == std::string::npos) {
    if (req.size() > 8192)
      return respond(fd, 431, "Request Header Fields Too Large", "text/plain", "too large\n");
    const ssize_t r = ::recv(fd, buf, sizeof buf, 0);
    if (r < 0 && errno == EINTR && !g_stop) continue;
    if (r <= 0) return;
    req.append(buf, static_cast<size_t>(r));
  }
  const size_t sp1 = req.find(' '), sp2 = sp1 == std::string::npos ? sp1 : req.find(' ', sp1 + 1);
  if (sp2 == std::string::npos) return respond(fd, 400, "Bad Request", "text/plain", "bad request\n");
  const std::string method = req.substr(0, sp1);
  std::string path = req.substr(sp1 + 1, sp2 - sp1 - 1);
  if (const size_t q = path.find('?'); q != std::string::npos) path.resize(q);
  const bool head = method == "HEAD";
  if (method != "GET" && !head) return respond(fd, 405, "Method Not Allowed", "text/plain", "GET only\n");
  const std::string model_path = model.binary ? "/model.glb" : "/model.gltf";
  if (path == "/" || path == "/index.html")
    return respond(fd, 200, "OK", "text/html; charset=utf-8", page, head);
  if (path == model_path)
    return respond(fd, 200, "OK", model.binary ? "model/gltf-binary" : "model/gltf+json",
                   std::string_view(reinterpret_cast<const char*>(model.gltf.data()), model.gltf.size()),
                   head);
  respond(fd, 404, "Not Found", "text/plain", "not found\n", head);
}

}  // namespace

ExitCode serve(const std::string& page, const ViewerModel& model, int port, std::string& error) {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (s < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return kExitWriteFailed;
  }
  const int one = 1;
  ::setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(s, 8) != 0) {
    error = "127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(s);
    return kExitWriteFailed;
  }
  socklen_t len = sizeof addr;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len);
  // SIGINT/SIGTERM end the loop (no SA_RESTART: accept() returns EINTR).
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  std::printf("http://127.0.0.1:%d/\n", ntohs(addr.sin_port));
  std::fflush(stdout);
  while (!g_stop) {
    const int c = ::accept4(s, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      error = std::string("accept: ") + std::strerror(errno);
      ::close(s);
      return kExitWriteFailed;
    }
    handle(c, page, model);
    ::shutdown(c, SHUT_WR);
    ::close(c);
  }
  ::close(s);
  return kExitOk;
}

}  // namespace p3ds::viewer
