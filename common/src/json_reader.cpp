#include "annsph/common/json_reader.hpp"

#include <cmath>
#include <sstream>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"

namespace annsph {
using nlohmann::json;

JsonReader::JsonReader(const json& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.is_object()) throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": expected a JSON object");
}

namespace {
// Where the parser is, for the duplicate-key check: one frame per open object or array.
struct Frame {
  bool object;
  std::set<std::string> keys;
  std::string key;
  long index = 0;
};
std::string path_of(const std::vector<Frame>& st) {
  std::string p;
  for (const auto& f : st) p += "/" + (f.object ? f.key : std::to_string(f.index));
  return p.empty() ? "/" : p;
}
}  // namespace

json JsonReader::parse_text(const std::string& text, const std::string& file) {
  std::vector<Frame> st;
  const auto element_done = [&] {
    if (!st.empty() && !st.back().object) ++st.back().index;
  };
  const json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start: st.push_back({true, {}, "", 0}); break;
      case json::parse_event_t::array_start: st.push_back({false, {}, "", 0}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!st.empty()) st.pop_back();
        element_done();
        break;
      case json::parse_event_t::key: {
        Frame& f = st.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw InputError(file + ": " + shorten(path_of(st), 300) + ": key given twice in the same object");
        break;
      }
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::parse_error& e) {
    // byte offset -> line for an editor-friendly message
    long line = 1;
    for (size_t i = 0; i < e.byte && i < text.size(); ++i) line += text[i] == '\n';
    throw InputError(located(file, line, "invalid JSON: " + shorten(e.what(), 300)));
  } catch (const json::exception& e) {  // out_of_range.406: a number beyond a double (1e999)
    throw InputError(file + ": invalid JSON: " + shorten(e.what(), 300));
  }
}

json JsonReader::parse_file(const std::string& file) { return parse_text(read_text_file(file), file); }

std::string JsonReader::where(const std::string& key) const {
  return file_ + ": " + path_ + "/" + key;
}

void JsonReader::fail(const std::string& key, const std::string& expected) const {
  std::string got;
  if (const json* v = find(key)) got = ", got " + shorten(v->dump());
  throw InputError(where(key) + ": expected " + expected + got);
}

const json* JsonReader::find(const std::string& key) const {
  auto it = node_.find(key);
  return it == node_.end() ? nullptr : &*it;
}

bool JsonReader::has(const std::string& key) const { return find(key) != nullptr; }

JsonReader JsonReader::child(const std::string& key) const {
  const json* v = find(key);
  if (!v) fail(key, "an object (required key missing)");
  if (!v->is_object()) fail(key, "an object");
  return JsonReader(*v, file_, path_ + "/" + key);
}

std::optional<JsonReader> JsonReader::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

double JsonReader::number(const std::string& key, std::optional<double> fallback) const {
  const json* v = find(key);
  if (!v) {
    if (fallback) return *fallback;
    fail(key, "a number (required key missing)");
  }
  if (!v->is_number()) fail(key, "a number");
  const double x = v->get<double>();
  if (!std::isfinite(x)) fail(key, "a finite number");
  return x;
}

double JsonReader::positive(const std::string& key, std::optional<double> fallback) const {
  const double x = number(key, fallback);
  if (!(x > 0)) fail(key, "a positive number");
  return x;
}

double JsonReader::in_range(const std::string& key, double lo, double hi,
                            std::optional<double> fallback) const {
  const double x = number(key, fallback);
  if (!(x >= lo && x <= hi)) {
    std::ostringstream s;
    s << "a number in [" << lo << ", " << hi << "]";
    fail(key, s.str());
  }
  return x;
}

long JsonReader::integer(const std::string& key, long lo, long hi, std::optional<long> fallback) const {
  const json* v = find(key);
  if (!v) {
    if (fallback) return *fallback;
    fail(key, "an integer (required key missing)");
  }
  if (!v->is_number_integer()) fail(key, "an integer");
  const long x = v->get<long>();
  if (x < lo || x > hi) fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool JsonReader::boolean(const std::string& key, std::optional<bool> fallback) const {
  const json* v = find(key);
  if (!v) {
    if (fallback) return *fallback;
    fail(key, "true or false (required key missing)");
  }
  if (!v->is_boolean()) fail(key, "true or false");
  return v->get<bool>();
}

std::string JsonReader::string(const std::string& key, std::optional<std::string> fallback) const {
  const json* v = find(key);
  if (!v) {
    if (fallback) return *fallback;
    fail(key, "a string (required key missing)");
  }
  if (!v->is_string()) fail(key, "a string");
  return v->get<std::string>();
}

std::string JsonReader::one_of(const std::string& key, const std::vector<std::string>& allowed,
                               std::optional<std::string> fallback) const {
  const std::string s = string(key, fallback);
  for (const auto& a : allowed)
    if (s == a) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, "one of " + list);
}

std::vector<double> JsonReader::numbers(const std::string& key,
                                        std::optional<std::vector<double>> fallback) const {
  const json* v = find(key);
  if (!v) {
    if (fallback) return *fallback;
    fail(key, "an array of numbers (required key missing)");
  }
  if (!v->is_array()) fail(key, "an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < v->size(); ++i) {
    const json& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      throw InputError(where(key) + "/" + std::to_string(i) + ": expected a finite number, got " + shorten(e.dump()));
    out.push_back(e.get<double>());
  }
  return out;
}

void JsonReader::reject_unknown(const std::set<std::string>& known) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (known.count(it.key())) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(file_ + ": " + path_ + "/" + shorten(it.key()) + ": unknown key (known keys here: " + list + ")");
  }
}

}  // namespace annsph
