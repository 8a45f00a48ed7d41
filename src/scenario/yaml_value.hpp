#pragma once
// A yaml-cpp node that knows its file and key path, reads typed values with range checks, and
// reports unknown keys: every error is `file:line:col: path: what (expected ...)`.
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "neuroloop/core/error.hpp"
#include "neuroloop/core/input_file.hpp"

namespace neuroloop::scenario {

using core::source_loc;

class yaml_value {
public:
    yaml_value(YAML::Node node, std::string file, std::string path);
    /// Parses `file` (a `what`, named at `named_at`); throws input_error if it is not a readable
    /// regular file or not valid YAML.
    static yaml_value load_file(const std::string& file, const source_loc& named_at, const std::string& what);
    /// Parses `text` as if it were `file`; throws input_error if it is not valid YAML.
    static yaml_value load_text(const std::string& text, const std::string& file);
    /// The node itself, for those who rewrite a document before reading it.
    YAML::Node node() const { return node_; }

    source_loc loc() const;
    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }
    bool is_map() const { return node_.IsMap(); }
    bool is_sequence() const { return node_.IsSequence(); }
    bool is_scalar() const { return node_.IsScalar(); }

    [[noreturn]] void fail(const std::string& what, const std::string& expected = {}) const;

    double as_number(double lo = -1e300, double hi = 1e300) const;
    std::size_t as_count(std::size_t lo = 0, std::size_t hi = SIZE_MAX) const;
    std::string as_string() const;
    bool as_bool() const;
    /// The path this scalar names, resolved against the folder of `relative_to_file`, after checking
    /// that it is a regular file of at most `max_bytes` (a `what`: "brain file", "motor file").
    std::string as_input_file(const std::string& relative_to_file, const std::string& what, std::uintmax_t max_bytes) const;
    /// The index of this scalar among `choices`; else fails as "unknown <what> 'x'", with did you
    /// mean and the choices.
    std::size_t as_choice(std::initializer_list<const char*> choices, const std::string& what) const;
    /// A list of three numbers, such as a position [x, y, z].
    std::array<double, 3> as_triple(double lo = -1e300, double hi = 1e300) const;

    // map access; every key asked for is remembered for finish()
    bool has(const std::string& key) const;
    yaml_value at(const std::string& key) const;  ///< required
    std::optional<yaml_value> get(const std::string& key) const;
    double number(const std::string& key, double fallback, double lo = -1e300, double hi = 1e300) const;
    std::string string(const std::string& key, const std::string& fallback) const;
    /// The map's entries in file order, as (key, value).
    std::vector<std::pair<std::string, yaml_value>> entries() const;
    /// Elements of a sequence.
    std::vector<yaml_value> items() const;
    /// Elements of a list of named things (`what`: "camera", "population", …): an element whose
    /// `name` an earlier one has is refused at it, naming the first.
    std::vector<yaml_value> named_items(const std::string& what) const;
    /// Throws on the first key of this map that no has/at/get/number/string asked for.
    void finish() const;

private:
    void require_map() const;
    YAML::Node node_;
    std::string file_, path_;
    std::shared_ptr<std::vector<std::string>> asked_ = std::make_shared<std::vector<std::string>>();
};

/// `path` resolved against the folder of `relative_to_file`, unless absolute.
std::string resolve_path(const std::string& path, const std::string& relative_to_file);

}  // namespace neuroloop::scenario
