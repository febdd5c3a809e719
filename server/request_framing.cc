#include "server/request_framing.h"

#include <algorithm>
#include <cctype>

namespace aeroel::server {

namespace {

constexpr std::size_t kMaxChunkLine = 1024;
// The method, the version and their spaces around a target: "OPTIONS " + " HTTP/1.1\r\n".
constexpr std::size_t kMaxMethodAndVersion = 32;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::size_t RequestFramer::line_end(std::string_view bytes, std::size_t from) {
  const std::size_t newline = bytes.find('\n', from);
  return newline == std::string_view::npos ? newline : newline + 1;
}

void RequestFramer::reset() {
  framing_ = Framing{};
  phase_ = Phase::head;
  scanned_ = pos_ = body_end_ = chunk_left_ = body_bytes_ = trailer_bytes_ = 0;
  chunked_ = false;
}

void RequestFramer::refuse(int status, const char* problem, std::string detail) {
  framing_.state = Framing::State::refused;
  framing_.status = status;
  framing_.problem = problem;
  framing_.detail = std::move(detail);
  phase_ = Phase::done;
}

void RequestFramer::parse_head(std::string_view head) {
  std::size_t at = line_end(head, 0);
  const std::string_view request_line = trim(head.substr(0, at));
  // RFC 9112 §3: method SP request-target SP HTTP-version, nothing else.
  const std::size_t first_space = request_line.find(' ');
  const std::size_t second_space = request_line.find(' ', first_space + 1);
  if (first_space == std::string_view::npos || second_space == std::string_view::npos ||
      request_line.find(' ', second_space + 1) != std::string_view::npos) {
    refuse(400, "bad-request-line", "the request line must be METHOD TARGET HTTP/1.1");
    return;
  }
  const std::string_view method = request_line.substr(0, first_space);
  const std::string_view target = request_line.substr(first_space + 1, second_space - first_space - 1);
  const std::string_view version = request_line.substr(second_space + 1);
  if (target.size() > limits_.max_target_bytes) {
    refuse(414, "uri-too-long",
           "the request target is " + std::to_string(target.size()) +
               " bytes; this service reads at most " + std::to_string(limits_.max_target_bytes));
    return;
  }
  if (version != "HTTP/1.1" && version != "HTTP/1.0") {
    refuse(version.substr(0, 5) == "HTTP/" ? 505 : 400, "unsupported-version",
           "this service speaks HTTP/1.1 (and 1.0), not '" + std::string(version.substr(0, 20)) + "'");
    return;
  }
  static const char* const kMethods[] = {"GET", "HEAD", "POST", "PUT", "DELETE", "PATCH", "OPTIONS"};
  bool known = false;
  for (const char* m : kMethods) known = known || method == m;
  if (!known) {
    refuse(501, "unsupported-method",
           "the method '" + std::string(method.substr(0, 20)) +
               "' is not one this service implements (methods are case-sensitive)");
    return;
  }
  bool has_length = false;
  bool has_host = false;
  std::size_t length = 0;
  while (at < head.size()) {
    const std::size_t start = at;
    at = line_end(head, at);
    if (at == std::string_view::npos) at = head.size();
    const std::string_view line = head.substr(start, at - start);
    if (trim(line).empty()) continue;  // the blank line that ends the head
    // RFC 9112 §5.1 and §5.2: whitespace before the colon and line folding must be
    // refused, since a proxy in front could read such a header otherwise than we do.
    if (line.front() == ' ' || line.front() == '\t') {
      refuse(400, "bad-header", "a header line starts with whitespace (obsolete line folding)");
      return;
    }
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || colon == 0) {
      refuse(400, "bad-header", "a header line has no name followed by ':'");
      return;
    }
    const std::string_view name = line.substr(0, colon);
    if (name.back() == ' ' || name.back() == '\t') {
      refuse(400, "bad-header", "whitespace between a header's name and its ':'");
      return;
    }
    const std::string_view value = trim(line.substr(colon + 1));
    if (equals_ignoring_case(name, "host")) has_host = true;
    if (equals_ignoring_case(name, "content-length")) {
      std::size_t parsed = 0;
      bool over = false;
      if (value.empty()) {
        refuse(400, "bad-content-length", "Content-Length is empty");
        return;
      }
      for (char c : value) {
        if (c < '0' || c > '9') {
          refuse(400, "bad-content-length",
                 "Content-Length must be a non-negative decimal integer, not '" +
                     std::string(value.substr(0, 40)) + "'");
          return;
        }
        if (!over) parsed = parsed * 10 + static_cast<std::size_t>(c - '0');
        over = over || parsed > limits_.max_body_bytes;
      }
      if (over) {
        refuse(413, "body-too-large",
               "Content-Length " + std::string(value.substr(0, 40)) +
                   " is larger than this service accepts (" +
                   std::to_string(limits_.max_body_bytes) + " bytes)");
        return;
      }
      if (has_length && parsed != length) {
        refuse(400, "bad-content-length", "two different Content-Length headers");
        return;
      }
      has_length = true;
      length = parsed;
    } else if (equals_ignoring_case(name, "transfer-encoding")) {
      if (!equals_ignoring_case(value, "chunked")) {
        refuse(501, "unsupported-transfer-encoding",
               "Transfer-Encoding '" + std::string(value.substr(0, 40)) +
                   "' is not supported; send chunked or a Content-Length");
        return;
      }
      chunked_ = true;
    } else if (equals_ignoring_case(name, "expect") &&
               equals_ignoring_case(value, "100-continue")) {
      framing_.expect_continue = true;
      framing_.expect_at = start;
    }
  }
  if (chunked_ && has_length) {
    // RFC 9112 §6.3: a message with both is a request-smuggling attempt or a broken client.
    refuse(400, "ambiguous-length", "both Transfer-Encoding and Content-Length are given");
    return;
  }
  if (version == "HTTP/1.1" && !has_host) {
    refuse(400, "missing-host", "an HTTP/1.1 request must have a Host header (RFC 9112 §3.2)");
    return;
  }
  framing_.expect_continue = framing_.expect_continue && (chunked_ || length > 0);
  pos_ = head.size();
  if (chunked_) {
    phase_ = Phase::chunk_size;
  } else {
    phase_ = Phase::body_length;
    body_end_ = head.size() + length;
  }
}

bool RequestFramer::request_line_too_long(std::string_view bytes) {
  // The request line, ended or not, longer than any target allowed: 414 rather than the
  // head's 431, since the target is what is too long.
  const std::size_t line = std::min(bytes.find('\n'), bytes.size());
  if (line <= limits_.max_target_bytes + kMaxMethodAndVersion) return false;
  refuse(414, "uri-too-long",
         "the request line passes " + std::to_string(line) +
             " bytes; this service reads a target of at most " +
             std::to_string(limits_.max_target_bytes));
  return true;
}

const Framing& RequestFramer::advance(std::string_view bytes) {
  if (phase_ == Phase::head) {
    const std::size_t from = scanned_ >= 3 ? scanned_ - 3 : 0;
    std::size_t end = std::string_view::npos;
    for (std::size_t i = from; i + 1 < bytes.size(); ++i) {
      if (bytes[i] != '\n') continue;
      if (bytes[i + 1] == '\n') {
        end = i + 2;
        break;
      }
      if (bytes[i + 1] == '\r' && i + 2 < bytes.size() && bytes[i + 2] == '\n') {
        end = i + 3;
        break;
      }
    }
    if (end == std::string_view::npos) {
      scanned_ = bytes.size();
      if (request_line_too_long(bytes)) return framing_;
      if (bytes.size() > limits_.max_head_bytes) {
        refuse(431, "headers-too-large",
               "the request line and headers exceed " + std::to_string(limits_.max_head_bytes) +
                   " bytes");
      }
      return framing_;
    }
    if (end > limits_.max_head_bytes) {
      if (request_line_too_long(bytes)) return framing_;
      refuse(431, "headers-too-large",
             "the request line and headers are " + std::to_string(end) +
                 " bytes; this service reads at most " + std::to_string(limits_.max_head_bytes));
      return framing_;
    }
    parse_head(bytes.substr(0, end));
    if (phase_ == Phase::done) return framing_;
  }
  for (;;) {
    switch (phase_) {
      case Phase::head:
      case Phase::done:
        return framing_;
      case Phase::body_length:
        if (bytes.size() < body_end_) return framing_;
        pos_ = body_end_;
        phase_ = Phase::done;
        break;
      case Phase::chunk_size: {
        const std::size_t end = line_end(bytes, pos_);
        if (end == std::string_view::npos) {
          if (bytes.size() - pos_ > kMaxChunkLine) {
            refuse(400, "bad-chunk", "a chunk-size line is longer than 1024 bytes");
          }
          return framing_;
        }
        std::size_t size = 0;
        std::size_t digits = 0;
        for (std::size_t i = pos_; i < end && hex_digit(bytes[i]) >= 0; ++i, ++digits) {
          if (size <= limits_.max_body_bytes) size = size * 16 + hex_digit(bytes[i]);
        }
        if (digits == 0) {
          refuse(400, "bad-chunk", "a chunk-size line has no hexadecimal size");
          return framing_;
        }
        body_bytes_ += std::min(size, limits_.max_body_bytes + 1);
        if (body_bytes_ > limits_.max_body_bytes) {
          refuse(413, "body-too-large",
                 "the chunked body is larger than this service accepts (" +
                     std::to_string(limits_.max_body_bytes) + " bytes)");
          return framing_;
        }
        pos_ = end;
        chunk_left_ = size;
        phase_ = size == 0 ? Phase::trailers : Phase::chunk_data;
        break;
      }
      case Phase::chunk_data: {
        const std::size_t data_end = pos_ + chunk_left_;
        if (bytes.size() < data_end + 1) return framing_;
        std::size_t next = data_end;
        if (bytes[next] == '\r') {
          if (bytes.size() < data_end + 2) return framing_;
          ++next;
        }
        if (bytes[next] != '\n') {
          refuse(400, "bad-chunk", "a chunk's data is not followed by CRLF");
          return framing_;
        }
        pos_ = next + 1;
        phase_ = Phase::chunk_size;
        break;
      }
      case Phase::trailers: {
        const std::size_t end = line_end(bytes, pos_);
        const std::size_t line = (end == std::string_view::npos ? bytes.size() : end) - pos_;
        if (trailer_bytes_ + line > limits_.max_head_bytes) {
          refuse(431, "headers-too-large",
                 "the chunked trailers exceed " + std::to_string(limits_.max_head_bytes) + " bytes");
          return framing_;
        }
        if (end == std::string_view::npos) return framing_;
        trailer_bytes_ += line;
        const bool blank = end - pos_ <= 2 && (bytes[pos_] == '\r' || bytes[pos_] == '\n');
        pos_ = end;
        if (blank) phase_ = Phase::done;
        break;
      }
    }
    if (phase_ == Phase::done) {
      framing_.state = Framing::State::complete;
      framing_.length = pos_;
      return framing_;
    }
  }
}

}  // namespace aeroel::server
