#pragma once
// A minimal reader of OpenFOAM dictionary syntax for the writer tests: comments,
// `key value...;` entries, `key { ... }` sub-dictionaries and `( ... )` lists. It is
// deliberately independent of the writer so that the tests check the text, not
// the code that made it. Throws std::runtime_error on anything unbalanced.
#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace wetgran::rheology::fixtures {

struct FoamDict {
  std::map<std::string, std::vector<std::string>> entries;  // tokens of `key tokens;`
  std::map<std::string, std::shared_ptr<FoamDict>> dicts;
  std::vector<std::string> order;                           // keys in file order
};

inline std::vector<std::string> foamTokens(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (text.compare(i, 2, "//") == 0) { i = text.find('\n', i); if (i == std::string::npos) break; continue; }
    if (text.compare(i, 2, "/*") == 0) {
      const auto end = text.find("*/", i + 2);
      if (end == std::string::npos) throw std::runtime_error("unterminated /* comment");
      i = end + 2;
      continue;
    }
    if (std::string("{}();[]").find(c) != std::string::npos) { out.emplace_back(1, c); ++i; continue; }
    if (c == '"') {
      const auto end = text.find('"', i + 1);
      out.push_back(text.substr(i, end - i + 1));
      i = end + 1;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
           std::string("{}();[]\"").find(text[j]) == std::string::npos) ++j;
    out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

inline std::shared_ptr<FoamDict> parseFoamTokens(const std::vector<std::string>& t, std::size_t& k, bool nested) {
  auto d = std::make_shared<FoamDict>();
  while (k < t.size()) {
    if (t[k] == "}") {
      if (!nested) throw std::runtime_error("unbalanced }");
      ++k;
      return d;
    }
    const std::string key = t[k++];
    if (k < t.size() && t[k] == "{") {
      ++k;
      d->dicts[key] = parseFoamTokens(t, k, true);
      d->order.push_back(key);
      continue;
    }
    std::vector<std::string> value;
    int depth = 0;
    while (k < t.size() && !(t[k] == ";" && depth == 0)) {
      if (t[k] == "(" || t[k] == "[") ++depth;
      if (t[k] == ")" || t[k] == "]") --depth;
      if (depth < 0) throw std::runtime_error("unbalanced ) in entry " + key);
      value.push_back(t[k++]);
    }
    if (k == t.size()) throw std::runtime_error("entry '" + key + "' has no ';'");
    ++k;
    d->entries[key] = value;
    d->order.push_back(key);
  }
  if (nested) throw std::runtime_error("missing }");
  return d;
}

inline std::shared_ptr<FoamDict> parseFoamDictionary(const std::string& text) {
  const auto tokens = foamTokens(text);
  std::size_t k = 0;
  return parseFoamTokens(tokens, k, false);
}

// The numbers of a `( a b c )` list entry.
inline std::vector<double> foamList(const std::vector<std::string>& tokens) {
  std::vector<double> out;
  for (const auto& s : tokens) {
    if (s != "(" && s != ")") out.push_back(std::stod(s));
  }
  return out;
}

}  // namespace wetgran::rheology::fixtures
