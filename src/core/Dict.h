#pragma once
// A YAML dictionary with its defaults from etc/, read the OpenFOAM way: the code asks for
// each key with the type and range it needs; what the user wrote and nobody asked for is an
// error naming the file, line, column, key path and the keys that are valid there.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tabletsim {

// Closed or open bounds for a number; the message says which.
struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false;
    bool maxOpen = false;

    static Range atLeast(double v) { return {v, std::numeric_limits<double>::infinity(), false, false}; }
    static Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true, false}; }
    static Range between(double lo, double hi) { return {lo, hi, false, false}; }
    static Range positive() { return above(0.0); }
    static Range fraction() { return between(0.0, 1.0); }
    bool contains(double v) const;
    std::string describe() const;
};

class Dict {
public:
    // Reads `file` (its name as given appears in every message). When `defaultsFile` is
    // given, a key missing from `file` takes its value there. Both must hold `format: 1`.
    static Dict read(const std::filesystem::path& file, const std::filesystem::path& defaultsFile = {});
    // Only the defaults: what a case without this file gets.
    static Dict defaultsOnly(const std::filesystem::path& defaultsFile);
    // From text (tests, generated input); `name` stands for the file in messages.
    static Dict parse(const std::string& text, const std::string& name, const std::string& defaultsText = {},
                      const std::string& defaultsName = {});

    bool has(const std::string& key) const;     // in the user's file or the defaults
    bool userHas(const std::string& key) const; // in the user's file only

    double number(const std::string& key, const Range& range = {}) const;
    long long integer(const std::string& key, const Range& range = {}) const;
    bool flag(const std::string& key) const;
    std::string text(const std::string& key) const;
    // A name that must be one of `choices`; the message lists them.
    std::string word(const std::string& key, const std::vector<std::string>& choices) const;
    std::vector<std::string> texts(const std::string& key) const; // a list of text values
    // A list of names, each one of `choices`.
    std::vector<std::string> words(const std::string& key, const std::vector<std::string>& choices) const;
    std::vector<double> numbers(const std::string& key, const Range& range = {}, std::size_t minCount = 0,
                                std::size_t maxCount = std::numeric_limits<std::size_t>::max()) const;
    // A fixed-length vector, e.g. a point (m).
    std::vector<double> vector(const std::string& key, std::size_t count, const Range& range = {}) const;

    // A nested dictionary (a YAML map). Missing in both files: an error unless `optional`.
    Dict sub(const std::string& key) const;
    std::optional<Dict> optionalSub(const std::string& key) const;
    // The keys of a map whose keys are names chosen by the user (e.g. probe names).
    std::vector<std::string> userKeys() const;
    // The keys present (user's and defaults'), for maps of named entries such as materials.
    std::vector<std::string> keys() const;
    // A list of dictionaries, e.g. particle types.
    std::vector<Dict> list(const std::string& key) const;

    // Mark a key as known without reading it (read by someone else, e.g. a pass-through).
    void accept(const std::string& key) const;
    // Error if the user's file holds a key nobody asked for (checked recursively below this
    // level for every sub-dictionary handed out), or a duplicate key.
    void checkUnknown() const;

    // An InputError pointing at `key` (its line in whichever file it came from).
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;
    // Where this dictionary or one of its keys is: "system/fluid.yaml:4:3".
    std::string where(const std::string& key = {}) const;
    std::string path(const std::string& key = {}) const; // key path, e.g. "collision.type"
    const std::string& fileName() const { return file_; }

    // Values taken from the defaults (key path, value as written there), in reading order.
    const std::vector<std::pair<std::string, std::string>>& defaultsUsed() const { return tracker_->fromDefaults; }

    // The merged view (user over defaults) as YAML, for printing what a case runs with.
    YAML::Node merged() const;

private:
    struct Tracker {
        std::map<std::string, std::set<std::string>> accessed; // key path -> keys read there
        std::vector<std::pair<std::string, YAML::Node>> maps;  // user maps handed out, by path
        std::vector<std::pair<std::string, std::string>> fromDefaults;
        std::set<std::string> reported; // key paths in fromDefaults
    };
    Dict(YAML::Node user, YAML::Node defaults, std::string file, std::string defaultsFile, std::string path,
         std::shared_ptr<Tracker> tracker);
    // The node for `key` (user's first) and the file it came from; null if in neither.
    std::pair<YAML::Node, const std::string*> lookup(const std::string& key) const;
    YAML::Node require(const std::string& key, const std::string& expected) const;
    void touch(const std::string& key) const;
    [[noreturn]] void failAt(const YAML::Node& node, const std::string& file, const std::string& key,
                             const std::string& what) const;

    YAML::Node user_;
    YAML::Node defaults_;
    std::string file_;
    std::string defaultsFile_;
    std::string path_;
    std::shared_ptr<Tracker> tracker_;
};

} // namespace tabletsim
