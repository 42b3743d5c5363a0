#include "core/Dictionary.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

namespace sph {

namespace {
std::string joinWords(const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
    return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    // Levenshtein's, with two neighbouring letters swapped counting one edit (the optimal
    // string alignment distance): endTmie is one edit from endTime.
    std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
    // (unsigned char: std::tolower of a negative char, a byte above 127, is undefined)
    const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = lower(a[i - 1]) == lower(b[j - 1]);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1]))
                cur[j] = std::min(cur[j], before[j - 2] + 1);
        }
        std::swap(before, prev);
        std::swap(prev, cur);
    }
    return prev[b.size()];
}
} // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

Dictionary Dictionary::load(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(name, 0, "", "file not found (a required case file)");
    // One document a file: LoadFile reads the first and would drop the rest silently. (Not
    // YAML::LoadAllFromFile: yaml-cpp 0.7's loops forever on some broken input, which the
    // fuzzing found.) A '---' line after the first content starts a second document; a '...'
    // line ends the document, and anything but comments after it is another one.
    bool content = false;
    {
        std::ifstream in(file);
        int lineNo = 0, endLine = 0;
        const auto isMarker = [](const std::string& line, const char* m) {
            return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' ||
                                             line[3] == '\t' || line[3] == '\r' || line[3] == '#');
        };
        for (std::string line; std::getline(in, line);) {
            ++lineNo;
            const bool marker = isMarker(line, "---");
            if (marker && content)
                throw InputError(name, lineNo, "",
                                 "a second YAML document ('---'): a case file holds one; merge "
                                 "the two or remove the '---'");
            const auto first = line.find_first_not_of(" \t\r");
            const bool text = first != std::string::npos && line[first] != '#';
            if (endLine > 0 && text && !isMarker(line, "..."))
                throw InputError(name, lineNo, "",
                                 "a second YAML document, after the end of the first ('...' on "
                                 "line " +
                                     std::to_string(endLine) +
                                     "), which would be ignored: a case file holds one; remove "
                                     "the '...'");
            if (isMarker(line, "...")) {
                if (endLine == 0) endLine = lineNo;
            } else if (!marker && text) {
                content = true;
            }
        }
    }
    YAML::Node root;
    try {
        root = YAML::LoadFile(name);
    } catch (const YAML::ParserException& e) {
        throw InputError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
        throw InputError(name, 0, "", std::string("cannot be read: ") + e.what());
    }
    if (!root || root.IsNull())
        throw InputError(name, 0, "",
                         content ? "holds no 'key: value' lines that YAML reads (check the "
                                   "first lines after the comments)"
                                 : "the file is empty");
    if (!root.IsMap())
        throw InputError(name, root.Mark().line + 1, "",
                         "expected a mapping of 'key: value' lines at the top level");
    return Dictionary(root, name, "");
}

Dictionary::Dictionary(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {
    // Every key a word, given once: yaml-cpp accepts a repeated key, and every lookup would
    // silently take the first one (a repeated set name in 0/particles.yaml would even read the
    // first set twice).
    std::map<std::string, int> seen;
    for (const auto& kv : node_) {
        const int keyLine = kv.first.Mark().line + 1;
        if (kv.first.IsSequence() || kv.first.IsMap())
            throw InputError(file_, keyLine,
                             prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1),
                             std::string("a key must be a word, found a ") +
                                 (kv.first.IsSequence() ? "list" : "mapping"));
        const std::string key = kv.first.as<std::string>();
        if (key == "<<")
            throw InputError(file_, keyLine, prefix_ + key,
                             "YAML merge keys ('<<: *anchor') are not read by sphFoam's YAML "
                             "library: write the keys out");
        const auto [it, added] = seen.emplace(key, keyLine);
        if (!added)
            throw InputError(file_, keyLine, prefix_ + key,
                             "duplicate key (first given on line " + std::to_string(it->second) +
                                 "); give each key once");
    }
}

bool Dictionary::has(const std::string& key) const {
    for (const auto& kv : node_)
        if (kv.first.as<std::string>() == key) return true;
    return false;
}

int Dictionary::line(const std::string& key) const {
    for (const auto& kv : node_)
        if (kv.first.as<std::string>() == key) return kv.first.Mark().line + 1;
    return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
}

void Dictionary::fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, line(key), prefix_ + key, what);
}

YAML::Node Dictionary::value(const std::string& key) {
    known_.insert(key);
    for (const auto& kv : node_)
        if (kv.first.as<std::string>() == key) return kv.second;
    return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node Dictionary::required(const std::string& key) {
    YAML::Node n = value(key);
    if (!n.IsDefined()) {
        // A misspelt required key: name it here, since finish() is never reached.
        for (const auto& kv : node_) {
            const std::string k = kv.first.as<std::string>();
            if (!known_.count(k) && !expected_.count(k) &&
                editDistance(k, key) <= std::max<std::size_t>(1, key.size() / 4))
                throw InputError(file_, kv.first.Mark().line + 1, prefix_ + k,
                                 "unknown key (did you mean '" + key + "'?); '" + prefix_ + key +
                                     "' is required");
        }
        // With the keys declared, any other key is unknown now: named before the missing one.
        if (!expected_.empty())
            for (const auto& kv : node_) {
                const std::string k = kv.first.as<std::string>();
                if (!known_.count(k) && !expected_.count(k)) unknownKey(kv.first, key);
            }
        fail(key, "required key is missing");
    }
    if (n.IsNull()) fail(key, "has no value");
    return n;
}

template <class T>
T Dictionary::convert(const std::string& key, const YAML::Node& n, const char* type) {
    if (!n.IsScalar())
        fail(key, std::string("expected ") + type + ", found a " +
                      (n.IsSequence() ? "list" : "mapping"));
    try {
        return n.as<T>();
    } catch (const YAML::Exception&) {
        fail(key, std::string("expected ") + type + ", found '" + n.Scalar() + "'");
    }
}

double Dictionary::getScalar(const std::string& key) {
    const double v = convert<double>(key, required(key), "a number");
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
}
int Dictionary::getInt(const std::string& key) {
    return convert<int>(key, required(key), "an integer");
}
bool Dictionary::getBool(const std::string& key) {
    return convert<bool>(key, required(key), "yes/no (true/false)");
}
std::string Dictionary::getWord(const std::string& key) {
    return convert<std::string>(key, required(key), "a word");
}

Vec3 Dictionary::getVector(const std::string& key, int dim) {
    return toVector(required(key), prefix_ + key, line(key), dim);
}

Eigen::Matrix3d Dictionary::getTensor(const std::string& key) {
    const YAML::Node n = required(key);
    const auto fail = [&](const std::string& what) {
        throw InputError(file_, line(key), prefix_ + key,
                         "expected a tensor, 9 numbers (xx xy xz yx yy yz zx zy zz) or 3 rows of "
                         "3, such as [[1, 0, 0], [0, 1, 0], [0, 0, 1]]" +
                             what);
    };
    if (!n.IsSequence() || (n.size() != 9 && n.size() != 3)) fail("");
    Eigen::Matrix3d t;
    if (n.size() == 3) {
        for (int r = 0; r < 3; ++r)
            t.row(r) = toVector(n[r], prefix_ + key + " row " + std::to_string(r + 1), line(key), 3)
                           .transpose();
        return t;
    }
    for (int k = 0; k < 9; ++k) {
        double v = 0.0;
        try {
            v = n[k].as<double>();
        } catch (const YAML::Exception&) {
            fail(", component " + std::to_string(k + 1) + " is not a number");
        }
        if (!std::isfinite(v)) fail(", component " + std::to_string(k + 1) + " is not finite");
        t(k / 3, k % 3) = v;
    }
    return t;
}

Vec3 Dictionary::toVector(const YAML::Node& n, const std::string& fullKey, int keyLine,
                          int dim) const {
    const std::string expected = "a vector of " + std::to_string(dim) + " numbers, such as [" +
                                 (dim == 1   ? "0"
                                  : dim == 2 ? "0, 0"
                                             : "0, 0, 0") +
                                 "]";
    auto fail = [&](const std::string& what) { throw InputError(file_, keyLine, fullKey, what); };
    if (!n.IsSequence()) fail("expected " + expected);
    if (static_cast<int>(n.size()) != dim)
        fail("expected " + expected + " (the case is " + std::to_string(dim) + "D), found " +
             std::to_string(n.size()) + " components");
    Vec3 v = Vec3::Zero();
    for (int k = 0; k < dim; ++k) {
        try {
            v[k] = n[k].as<double>();
        } catch (const YAML::Exception&) {
            fail("expected " + expected + ", component " + std::to_string(k + 1) +
                 " is not a number");
        }
        if (!std::isfinite(v[k])) fail("expected finite components");
    }
    return v;
}

double Dictionary::getScalar(const std::string& key, double def) {
    return value(key).IsDefined() ? getScalar(key) : def;
}
int Dictionary::getInt(const std::string& key, int def) {
    return value(key).IsDefined() ? getInt(key) : def;
}
bool Dictionary::getBool(const std::string& key, bool def) {
    return value(key).IsDefined() ? getBool(key) : def;
}
std::string Dictionary::getWord(const std::string& key, const std::string& def) {
    return value(key).IsDefined() ? getWord(key) : def;
}
Vec3 Dictionary::getVector(const std::string& key, int dim, const Vec3& def) {
    return value(key).IsDefined() ? getVector(key, dim) : def;
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& choices,
                                  const std::optional<std::string>& def) {
    const std::string word = def && !value(key).IsDefined() ? *def : getWord(key);
    if (std::find(choices.begin(), choices.end(), word) == choices.end()) {
        std::string hint = closestMatch(word, choices);
        fail(key, "unknown value '" + word + "'" +
                      (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                      ". Valid values are: " + joinWords(choices));
    }
    return word;
}

std::vector<Vec3> Dictionary::getVectorList(const std::string& key, int dim) {
    const YAML::Node n = required(key);
    if (!n.IsSequence() || n.size() == 0)
        fail(key, "expected a list of points such as [[0, 0" + std::string(dim == 3 ? ", 0" : "") +
                      "]]");
    std::vector<Vec3> out;
    for (std::size_t k = 0; k < n.size(); ++k)
        out.push_back(toVector(n[k], prefix_ + key + "[" + std::to_string(k) + "]",
                               n[k].Mark().line + 1, dim));
    return out;
}

std::vector<std::string> Dictionary::getChoiceList(const std::string& key,
                                                   const std::vector<std::string>& choices,
                                                   const std::vector<std::string>& def) {
    const YAML::Node n = value(key);
    if (!n.IsDefined()) return def;
    if (!n.IsSequence() || n.size() == 0)
        fail(key, "expected a list of words such as [" + choices.front() + "]");
    std::vector<std::string> out;
    for (const auto& item : n) {
        const std::string word = item.IsScalar() ? item.Scalar() : "";
        if (std::find(choices.begin(), choices.end(), word) == choices.end()) {
            const std::string hint = closestMatch(word, choices);
            fail(key, "unknown value '" + word + "'" +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                          ". Valid values are: " + joinWords(choices));
        }
        out.push_back(word);
    }
    return out;
}

std::vector<std::string> Dictionary::getWordList(const std::string& key) {
    const YAML::Node n = required(key);
    if (!n.IsSequence() || n.size() == 0) fail(key, "expected a list of words such as [walls]");
    std::vector<std::string> out;
    for (const auto& item : n) {
        if (!item.IsScalar() || item.Scalar().empty())
            fail(key, "expected a list of words such as [walls]");
        out.push_back(item.Scalar());
    }
    return out;
}

double Dictionary::requirePositive(const std::string& key, double v) const {
    if (!(v > 0.0)) fail(key, "must be positive, found " + numberText(v));
    return v;
}
double Dictionary::requireNonNegative(const std::string& key, double v) const {
    if (!(v >= 0.0)) fail(key, "must not be negative, found " + numberText(v));
    return v;
}

Dictionary Dictionary::subDict(const std::string& key) {
    const YAML::Node n = required(key);
    if (!n.IsMap()) fail(key, "expected a mapping of 'key: value' entries");
    return Dictionary(n, file_, prefix_ + key + ".");
}

std::optional<Dictionary> Dictionary::optionalSubDict(const std::string& key) {
    if (!value(key).IsDefined()) return std::nullopt;
    return subDict(key);
}

std::vector<Dictionary> Dictionary::subDictList(const std::string& key) {
    const YAML::Node n = required(key);
    if (!n.IsSequence()) fail(key, "expected a list ('- ...' entries)");
    std::vector<Dictionary> out;
    for (std::size_t k = 0; k < n.size(); ++k) {
        if (!n[k].IsMap())
            throw InputError(file_, n[k].Mark().line + 1, prefix_ + key,
                             "entry " + std::to_string(k + 1) + " must be a mapping");
        out.emplace_back(n[k], file_, prefix_ + key + "[" + std::to_string(k) + "].");
    }
    return out;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
    return out;
}

void Dictionary::expectKeys(const std::vector<std::string>& keys,
                            const std::vector<std::pair<std::string, std::string>>& mistakes) {
    expected_.insert(keys.begin(), keys.end());
    mistakes_.insert(mistakes_.end(), mistakes.begin(), mistakes.end());
}

void Dictionary::unknownKey(const YAML::Node& keyNode, const std::string& missing) const {
    std::set<std::string> valid = known_;
    valid.insert(expected_.begin(), expected_.end());
    const std::vector<std::string> known(valid.begin(), valid.end());
    const std::string key = keyNode.as<std::string>();
    std::string what = "unknown key";
    const auto mistake = std::find_if(mistakes_.begin(), mistakes_.end(),
                                      [&](const auto& m) { return m.first == key; });
    if (mistake != mistakes_.end()) {
        what += " (" + mistake->second + ")";
    } else if (const std::string hint = closestMatch(key, known); !hint.empty()) {
        what += " (did you mean '" + hint + "'?)";
    }
    what += ". Valid keys here are: " + joinWords(known);
    if (!missing.empty()) what += "; '" + prefix_ + missing + "' is required";
    throw InputError(file_, keyNode.Mark().line + 1, prefix_ + key, what);
}

void Dictionary::finish() const {
    for (const auto& kv : node_) {
        const std::string key = kv.first.as<std::string>();
        if (!known_.count(key) && !expected_.count(key)) unknownKey(kv.first, "");
    }
}

} // namespace sph
