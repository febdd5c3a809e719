// Where one HTTP/1.1 request ends in the bytes a connection has sent, and whether it may be
// served at all, decided before a handler thread sees it: the message body's length comes
// from Content-Length or chunked transfer coding as RFC 9112 §6 says, and every limit (head
// size, target length, body size, trailers) is enforced on the bytes as they arrive, so that
// no request is read whole before it is refused. What RFC 9112 says a server must reject
// is refused here (a malformed request line, whitespace before a header's colon, folded
// header lines, an HTTP/1.1 request without Host, both framings at once), so that the
// gate and the HTTP library behind it can never disagree on where a request ends.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace aeroel::server {

struct FramingLimits {
  std::size_t max_head_bytes = 16384;  // request line and headers (and chunked trailers)
  std::size_t max_target_bytes = 8192;
  std::size_t max_body_bytes = 1 << 20;
};

struct Framing {
  enum class State { incomplete, complete, refused };
  State state = State::incomplete;
  std::size_t length = 0;        // complete: bytes of the request, head and body
  bool expect_continue = false;  // complete head with "Expect: 100-continue" and a body
  std::size_t expect_at = 0;     // where that header's name starts
  int status = 0;                // refused: the HTTP status
  std::string problem;           // refused: the problem type (docs/service.md)
  std::string detail;            // refused: what was wrong, for the client
};

// Frames one request at the start of a buffer that grows as bytes arrive: call `advance`
// with the whole buffer after each read; it resumes where it stopped. After `complete`,
// `reset` frames the next request (the buffer's first `length` bytes having been dropped).
class RequestFramer {
 public:
  explicit RequestFramer(FramingLimits limits) : limits_(limits) {}

  const Framing& advance(std::string_view bytes);
  const Framing& framing() const { return framing_; }
  void reset();

 private:
  enum class Phase { head, body_length, chunk_size, chunk_data, trailers, done };

  void parse_head(std::string_view head);
  void refuse(int status, const char* problem, std::string detail);
  // Refuses (414) and returns true when the request line is longer than any allowed target.
  bool request_line_too_long(std::string_view bytes);
  // The end of the line starting at `from` (the index after its '\n'), or npos.
  static std::size_t line_end(std::string_view bytes, std::size_t from);

  FramingLimits limits_;
  Framing framing_;
  Phase phase_ = Phase::head;
  std::size_t scanned_ = 0;  // bytes already searched for the end of the head
  std::size_t pos_ = 0;      // the next unparsed byte of the body
  std::size_t body_end_ = 0;
  std::size_t chunk_left_ = 0;
  std::size_t body_bytes_ = 0;
  std::size_t trailer_bytes_ = 0;
  bool chunked_ = false;
};

}  // namespace aeroel::server
