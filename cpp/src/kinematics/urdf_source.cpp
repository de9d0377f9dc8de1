#include "urdf_source.hpp"

#include "timejerk/common/errors.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <mutex>
#include <string>

namespace timejerk {
namespace {

// Hostile files: the XML parser (TinyXML) recurses once per nesting level and overflows the stack
// around 40,000 levels, and reading a FIFO or /dev/zero never ends. So only regular files of at
// most kMaxUrdfBytes are read (opened non-blocking, checked with fstat), and the text's element
// nesting is bounded before the parser sees it. A URDF nests about 4 deep.
constexpr std::size_t kMaxUrdfBytes = std::size_t{64} << 20;  // [B]
constexpr int kMaxUrdfDepth = 200;

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) argument_error_in("source", "cannot read URDF file '", path, "'");
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } close_fd{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
    argument_error_in("source", "URDF file '", path, "' is not a regular file");
  if (static_cast<std::uintmax_t>(info.st_size) > kMaxUrdfBytes)
    argument_error_in("source", "URDF file '", path, "' has ", info.st_size,
                      " bytes, more than the ", kMaxUrdfBytes, " allowed");
  std::string text;
  char buffer[1 << 16];
  for (;;) {  // at most kMaxUrdfBytes + 1 even if the file grows meanwhile
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      argument_error_in("source", "cannot read URDF file '", path, "'");
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > kMaxUrdfBytes)
      argument_error_in("source", "URDF file '", path, "' has more than the ", kMaxUrdfBytes,
                        " bytes allowed");
  }
  return text;
}

// The deepest element nesting of `xml`, counted like an XML parser (comments, CDATA, processing
// instructions, declarations and quoted attribute values skipped); stops early past `limit`.
// Unclosed constructs count as open to the end, so the estimate is never below the parser's.
int nesting_depth(const std::string& xml, int limit) {
  int depth = 0, deepest = 0;
  const auto skip_to = [&](std::size_t from, const char* end) {
    const auto at = xml.find(end, from);
    return at == std::string::npos ? xml.size() : at + std::char_traits<char>::length(end);
  };
  std::size_t i = 0;
  while (i < xml.size()) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skip_to(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_to(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skip_to(i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0) {
      i = skip_to(i + 2, ">");
    } else if (xml.compare(i, 2, "</") == 0) {
      depth = std::max(depth - 1, 0);
      i = skip_to(i + 2, ">");
    } else {  // a start tag: to its '>' outside quotes; "/>" closes it at once
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < xml.size(); ++j) {
        if (quote) {
          if (xml[j] == quote) quote = 0;
        } else if (xml[j] == '"' || xml[j] == '\'') {
          quote = xml[j];
        } else if (xml[j] == '>') {
          break;
        }
      }
      const bool empty = j < xml.size() && xml[j - 1] == '/';
      if (!empty && ++depth > deepest) {
        deepest = depth;
        if (deepest > limit) return deepest;
      }
      i = j + 1;
    }
  }
  return deepest;
}

}  // namespace

std::string load_urdf_source(const std::string& source) {
  const auto first = source.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    argument_error("source", "", "must be a URDF file path or URDF XML text, got an empty string");
  const bool is_text = source[first] == '<';
  if (is_text && source.size() > kMaxUrdfBytes)
    argument_error_in("source", "the URDF text has ", source.size(), " bytes, more than the ",
                      kMaxUrdfBytes, " allowed");
  std::string text = is_text ? source : read_file(source);
  if (nesting_depth(text, kMaxUrdfDepth) > kMaxUrdfDepth)
    argument_error_in("source", "",
                      is_text ? std::string("the URDF text") : "URDF file '" + source + "'",
                      " nests elements more than ", kMaxUrdfDepth, " deep");
  return text;
}

namespace {

// Collects urdfdom's console_bridge messages so they end up in our exception, not on stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;  // warnings stay silent
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& xml) {
  // console_bridge's handler is process-global: serialise our swaps of it.
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  CapturingHandler handler;
  struct Restore {
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  };
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  {
    Restore restore;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.errors += e.what();
    }
  }
  if (!model)
    argument_error("source", "", "is not a valid URDF: ",
                   handler.errors.empty() ? "urdfdom could not parse it" : handler.errors);
  return model;
}

}  // namespace timejerk
