#include "common/urdf_file.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <vector>

#include "common/config.h"

namespace uchile {
namespace {

// urdfdom reports problems through console_bridge's global output handler; while a file is
// parsed, this handler collects them instead of printing them.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& ParseMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::string UrdfElementOf(const std::string& urdfdom_message) {
  // urdfdom writes "Joint [name]", "joint [name]", "Link [name]", "link 'name'" ...
  static const std::regex kJoint(R"((?:^|\W)[Jj]oint \[([^\]]*)\])");
  static const std::regex kLink(R"((?:^|\W)[Ll]ink [\['"]([^\]'"]*)[\]'"])");
  std::smatch match;
  if (std::regex_search(urdfdom_message, match, kJoint)) return "joint '" + match[1].str() + "'";
  if (std::regex_search(urdfdom_message, match, kLink)) return "link '" + match[1].str() + "'";
  return "";
}

urdf::ModelInterfaceSharedPtr ParseUrdfFile(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw ConfigError(file.string() + ": no such URDF file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw ConfigError(file.string() + ": cannot read the URDF file");

  CollectingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception;
  {
    const std::lock_guard<std::mutex> lock(ParseMutex());
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(text.str());
    } catch (const std::exception& e) {
      exception = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!exception.empty()) handler.errors.push_back(exception);
  if (model && handler.errors.empty()) return model;

  // Name the element: a joint if any message names one, else a link.
  std::string element;
  for (const auto& message : handler.errors) {
    const std::string found = UrdfElementOf(message);
    if (!found.empty() &&
        (element.empty() || (found.starts_with("joint") && element.starts_with("link")))) {
      element = found;
    }
  }
  std::string details;
  for (const auto& message : handler.errors) details += (details.empty() ? "" : "; ") + message;
  if (details.empty()) details = "urdfdom could not parse it";
  throw ConfigError(file.string() + ": " + (element.empty() ? "not a valid URDF" : element) + ": " +
                    details);
}

}  // namespace uchile
