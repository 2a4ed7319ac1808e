// Reading input files and parsing JSON with bounded depth, unique keys and finite numbers
// (see JsonFile.hpp).
#include "instances/io/JsonFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <vector>

#include "engine/model/InputError.hpp"

namespace mrcr {
namespace {

// 1-based line and column (in bytes) of the character before `chars_read`, nlohmann's count of
// characters read when it stopped (the offending one included): what an editor shows.
std::string lineAndColumn(const std::string& text, std::size_t chars_read) {
  const std::size_t end = std::min(std::max<std::size_t>(chars_read, 1), text.size() + 1);
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i + 1 < end; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(end - lineStart);
}

// Where nesting first passes `limit` (the SAX events carry no position): the opening bracket,
// found by a scan that skips strings.
std::size_t depthPosition(const std::string& text, int limit) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i + 1;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size();
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1, column 5:
// syntax error ..."; keep the description only (the position is computed above).
std::string description(const nlohmann::detail::exception& e) {
  std::string what = e.what();
  if (const std::size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
  if (what.rfind("parse error", 0) == 0)
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
  return what;
}

// The checks before the tree is built: depth, duplicate keys, and (through nlohmann's own
// parse_error callback) syntax and number overflow.
class Checker : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit Checker(int limit) : limit_(limit) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      problem_ = "duplicate key \"" + shownText(k) + "\"";
      duplicate_ = true;
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    position_ = position;
    // An overflowing number is a value of some field: name it ("robot.max_speed: ...").
    problem_ =
        ex.id == 406 ? path(true) + ": number out of range: " + description(ex) : "malformed JSON: " + description(ex);
    return false;
  }

  bool depthExceeded() const { return depthExceeded_; }
  bool duplicate() const { return duplicate_; }
  const std::string& problem() const { return problem_; }
  std::size_t position() const { return position_; }
  // "objects[3].center": where the parser is; without the last key for key errors, which name
  // the key themselves.
  std::string path(bool withLastKey = false) const {
    std::string out;
    for (const Frame& f : frames_) {
      if (&f == &frames_.back() && f.object && !withLastKey) break;
      if (f.object) out += (out.empty() ? "" : ".") + f.key;
      // Appended piece by piece: `"[" + std::string&&` trips GCC 12's false -Wrestrict (GCC bug 105651).
      else
        ((out += '[') += std::to_string(f.index == 0 ? 0 : f.index - 1)) += ']';
    }
    return out.empty() ? "top level" : shownText(out, 120);
  }

 private:
  struct Frame {
    bool object;
    std::size_t index = 0;  // array: values seen
    std::string key;        // object: the key of the value being read
    std::set<std::string> keys;
  };
  bool value() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    return true;
  }
  bool open(bool object) {
    value();
    if (static_cast<int>(frames_.size()) >= limit_) {
      depthExceeded_ = true;
      problem_ = "nested deeper than " + std::to_string(limit_) + " levels";
      return false;
    }
    frames_.push_back({object, 0, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  int limit_;
  std::vector<Frame> frames_;
  bool depthExceeded_ = false, duplicate_ = false;
  std::string problem_;
  std::size_t position_ = 0;
};

}  // namespace

std::string shownText(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < max_chars; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < text.size()) {
    // Cut on a UTF-8 character boundary, so the message stays valid text.
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
    if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xC0) out.pop_back();
    out += "...";
  }
  return out;
}

std::string readInputFile(const std::string& path, std::size_t max_bytes) {
  auto fail = [&](const std::string& why) -> std::string { throw InputError(path + ": cannot open (" + why + ")"); };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return fail(std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return fail("is a directory");
  if (!S_ISREG(st.st_mode)) return fail("not a regular file");
  const auto tooLarge = [&] {
    return fail("larger than " + std::to_string(max_bytes >> 20) + " MiB, the limit for an input file");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return tooLarge();
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) return tooLarge();  // grew meanwhile
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

nlohmann::json parseJson(const std::string& text, const std::string& source) {
  Checker checker(kMaxJsonDepth);
  if (!nlohmann::json::sax_parse(text, &checker)) {
    if (checker.duplicate()) throw InputError(source + ": " + checker.path() + ": " + checker.problem());
    const std::size_t at = checker.depthExceeded() ? depthPosition(text, kMaxJsonDepth) : checker.position();
    throw InputError(source + ": " + lineAndColumn(text, at) + ": " + shownText(checker.problem(), 160));
  }
  return nlohmann::json::parse(text);  // cannot fail: the same text passed the same parser
}

nlohmann::json loadJsonFile(const std::string& path) { return parseJson(readInputFile(path), path); }

}  // namespace mrcr
