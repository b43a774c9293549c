#pragma once
// Small pieces shared by the tts subcommands.

#include <stdexcept>
#include <string>
#include <vector>

namespace tts::cli {

// Bad input from the user (a malformed value, a missing file): one line, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command that finished and wants a particular exit code (e.g. tts sweep compare's 3 for a
// regression): thrown after its output is written, returned by main.
struct ExitStatus {
  int code;
};

// "1,2.5,-3" -> numbers; throws UsageError naming `flag` unless there are exactly
// `expected` (any count if expected < 0) well-formed numbers.
std::vector<double> ParseNumberList(const std::string& text, int expected, const std::string& flag);

// Throws UsageError unless `path` is a readable file.
void RequireFile(const std::string& path, const std::string& flag);

// Creates a directory and its parents; throws std::runtime_error if it cannot.
void MakeDirectories(const std::string& path);

// JSON array of numbers with enough digits to round-trip.
std::string JsonArray(const std::vector<double>& values);

}  // namespace tts::cli
