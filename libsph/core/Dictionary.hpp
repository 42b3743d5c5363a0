#pragma once
// A YAML mapping read with validation, the way OpenFOAM reads a dictionary: every lookup names
// the expected type, and errors name the file, the line and the key. Every key the reader asks
// for, present or not, is known; finish() rejects any other key with a "did you mean" hint.

#include "core/Vector.hpp"

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace sph {

class Dictionary {
public:
    /// Read a YAML file whose top level is a mapping. A missing, empty or unparsable file, or one
    /// that is not a mapping, throws InputError.
    static Dictionary load(const std::filesystem::path& file);

    Dictionary(YAML::Node node, std::string file, std::string prefix);

    const std::string& file() const { return file_; }
    /// The full key of this mapping with a trailing dot ("water.shapes[0]."), "" at the top.
    const std::string& prefix() const { return prefix_; }
    bool has(const std::string& key) const;

    /// A required value; missing or of the wrong type throws InputError.
    double getScalar(const std::string& key);
    int getInt(const std::string& key);
    bool getBool(const std::string& key);
    std::string getWord(const std::string& key);
    /// A vector of exactly `dim` components, padded with zeros to three.
    Vec3 getVector(const std::string& key, int dim);
    /// A 3 x 3 tensor: 9 numbers (xx xy xz yx yy yz zx zy zz, OpenFOAM's order) or 3 rows of 3.
    Eigen::Matrix3d getTensor(const std::string& key);

    /// Optional values: the default when the key is absent.
    double getScalar(const std::string& key, double def);
    int getInt(const std::string& key, int def);
    bool getBool(const std::string& key, bool def);
    std::string getWord(const std::string& key, const std::string& def);
    Vec3 getVector(const std::string& key, int dim, const Vec3& def);

    /// A word from a fixed list; anything else throws, listing the valid words.
    std::string getChoice(const std::string& key, const std::vector<std::string>& choices,
                          const std::optional<std::string>& def = std::nullopt);

    /// A list of vectors of `dim` components each, such as probe locations.
    std::vector<Vec3> getVectorList(const std::string& key, int dim);

    /// A list of words, each from a fixed list (such as the faces of a box).
    std::vector<std::string> getChoiceList(const std::string& key,
                                           const std::vector<std::string>& choices,
                                           const std::vector<std::string>& def);

    /// A required, non-empty list of words (such as the names of particle sets).
    std::vector<std::string> getWordList(const std::string& key);

    /// Checks on a value already read (the key is only used for the message).
    double requirePositive(const std::string& key, double value) const;
    double requireNonNegative(const std::string& key, double value) const;

    Dictionary subDict(const std::string& key);
    std::optional<Dictionary> optionalSubDict(const std::string& key);
    /// A sequence of mappings (such as a list of shapes).
    std::vector<Dictionary> subDictList(const std::string& key);
    /// The keys of this mapping, in file order (for mappings whose keys are names, such as sets).
    std::vector<std::string> keys() const;

    /// The keys this mapping may hold, declared before any is read, and what to say of a key
    /// that is a known mistake for one of them ({"period", "omega is the angular frequency
    /// ..."}). A required key that is missing is then reported after any key that is none of
    /// these: an unknown key is most often the missing one under another name (period for
    /// omega), as a misspelt one is (which is found without a declaration).
    void expectKeys(const std::vector<std::string>& keys,
                    const std::vector<std::pair<std::string, std::string>>& mistakes = {});

    /// Reject every key that no lookup asked for (nor expectKeys declared).
    void finish() const;

    /// 1-based line of a key (or of the mapping itself when the key is absent).
    int line(const std::string& key) const;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
    YAML::Node value(const std::string& key);
    YAML::Node required(const std::string& key);
    Vec3 toVector(const YAML::Node& n, const std::string& fullKey, int keyLine, int dim) const;
    template <class T> T convert(const std::string& key, const YAML::Node& n, const char* type);

    YAML::Node node_;
    std::string file_;
    std::string prefix_; // "viscosity." for a sub-dictionary, so messages give the full key
    std::set<std::string> known_;
    std::set<std::string> expected_; // expectKeys'
    std::vector<std::pair<std::string, std::string>> mistakes_;
    /// The InputError for `key`, a key no lookup asked for; `missing`, when not empty, the
    /// required key that is not there.
    [[noreturn]] void unknownKey(const YAML::Node& key, const std::string& missing) const;
};

/// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

} // namespace sph
