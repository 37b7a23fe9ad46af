#pragma once
// A case directory: system/ dictionaries over the defaults in etc/, constant/, time folders.
#include "Dict.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim {

// The tabletsim installation: $TABLETSIM_DIR if set, else the source tree this binary was
// built from (found from the executable's own path, then the compiled-in source path).
std::filesystem::path installDir();
std::filesystem::path etcDir();

class Case {
public:
    explicit Case(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system(const std::string& name) const;   // system/<name>.yaml
    std::filesystem::path defaults(const std::string& name) const; // etc/<name>.yaml
    std::filesystem::path constant(const std::string& relative) const;
    std::filesystem::path postProcessing(const std::string& tool) const;

    bool hasDictionary(const std::string& name) const;
    // system/<name>.yaml over etc/<name>.yaml; only the defaults when the case has none.
    // Messages name the file relative to where the user ran the program.
    Dict dictionary(const std::string& name) const;

    // The dictionaries every case may hold, in the order checkCase reports them.
    static const std::vector<std::string>& dictionaryNames();

private:
    std::filesystem::path root_;
};

} // namespace tabletsim
