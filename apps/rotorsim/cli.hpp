#pragma once
// Minimal command-line parsing shared by the rotorsim subcommands: --key value, --flag, repeated --set.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim {
/// `git describe --always --dirty` of the source tree at build time (tools/version.cmake); "unknown" outside git.
const char* build_version();
}  // namespace rotorsim

namespace rotorsim::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// `valued`: options that take a value; `flags`: options without one. Unknown options are errors.
  Args(int argc, char** argv, int first, const std::vector<std::string>& valued, const std::vector<std::string>& flags);
  bool has(const std::string& opt) const;
  std::string str(const std::string& opt) const;                       // required
  std::string str_or(const std::string& opt, const std::string& fallback) const;
  double num(const std::string& opt) const;                             // required
  double num_or(const std::string& opt, double fallback) const;
  std::vector<double> num_list(const std::string& opt) const;           // "0,10,20" or "0:10:140"
  const std::vector<std::string>& all(const std::string& opt) const;    // repeated option (e.g. --set)
  bool flag(const std::string& opt) const { return has(opt); }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  static const std::vector<std::string> kEmpty;
};

double parse_double(const std::string& what, const std::string& text);

}  // namespace rotorsim::cli
