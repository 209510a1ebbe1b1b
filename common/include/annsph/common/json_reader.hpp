#pragma once
// Validated reading of JSON configs: every error names the file and the JSON path
// (e.g. "scene.json: /rod/length_m: expected a positive number, got -1"), and keys the
// program does not know are errors, because a misspelt key silently ignored is a wrong run.
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace annsph {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& node, std::string file, std::string path = "");
  // Both throw InputError naming the file and line (syntax), the JSON path (a key given twice:
  // nlohmann would keep the last one silently) or the number (beyond the range of a double).
  static nlohmann::json parse_file(const std::string& file);
  static nlohmann::json parse_text(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  JsonReader child(const std::string& key) const;  // required object
  std::optional<JsonReader> optional_child(const std::string& key) const;

  double number(const std::string& key, std::optional<double> fallback = std::nullopt) const;
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt) const;
  double in_range(const std::string& key, double lo, double hi,
                  std::optional<double> fallback = std::nullopt) const;
  long integer(const std::string& key, long lo, long hi,
               std::optional<long> fallback = std::nullopt) const;
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt) const;
  std::string string(const std::string& key,
                     std::optional<std::string> fallback = std::nullopt) const;
  std::string one_of(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt) const;
  std::vector<double> numbers(const std::string& key,
                              std::optional<std::vector<double>> fallback = std::nullopt) const;

  // Throws naming the first key present in the object but not in `known`.
  void reject_unknown(const std::set<std::string>& known) const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  std::string where(const std::string& key = "") const;
  const nlohmann::json& node() const { return node_; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json* find(const std::string& key) const;
  nlohmann::json node_;
  std::string file_;
  std::string path_;
};

}  // namespace annsph
