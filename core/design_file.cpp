#include "design_file.h"

#include "atomic_file.h"
#include "fields.h"
#include "json_enums.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace armtune {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& what) {
    throw DesignFileError(field + ": " + what, field, 0);
}

/// "a number", "an array", "a string", ... for messages.
std::string typeName(const json& j) {
    if (j.is_number()) {
        return j.is_number_integer() ? "a whole number" : "a number";
    }
    const std::string name = j.type_name();
    return (name.find_first_of("aeiou") == 0 ? "an " : "a ") + name;
}

/// Reads the members of one JSON object, refusing unknown keys.
class ObjectReader {
public:
    ObjectReader(const json& object, std::string path) : m_object(object), m_path(std::move(path)) {
        if (!m_object.is_object()) {
            bad(m_path.empty() ? "(top level)" : m_path,
                "must be an object (got " + typeName(m_object) + ")");
        }
    }
    ~ObjectReader() = default;

    std::string field(const std::string& key) const {
        return m_path.empty() ? key : m_path + "." + key;
    }

    const json* find(const std::string& key) {
        m_known.insert(key);
        const auto it = m_object.find(key);
        return it == m_object.end() ? nullptr : &*it;
    }

    void number(const std::string& key, double& out) {
        if (const json* v = find(key)) {
            if (!v->is_number()) {
                bad(field(key), "must be a number (got " + typeName(*v) + ")");
            }
            out = v->get<double>();
            if (!std::isfinite(out)) {
                bad(field(key), "must be finite");
            }
        }
    }

    void integer(const std::string& key, int& out) {
        if (const json* v = find(key)) {
            if (!v->is_number_integer()) {
                bad(field(key), "must be a whole number (got " + typeName(*v) + ")");
            }
            const auto x = v->get<long long>();
            if (x < -2147483647LL || x > 2147483647LL) {
                bad(field(key), "is out of range (got " + std::to_string(x) + ")");
            }
            out = static_cast<int>(x);
        }
    }

    void boolean(const std::string& key, bool& out) {
        if (const json* v = find(key)) {
            if (!v->is_boolean()) {
                bad(field(key), "must be true or false (got " + typeName(*v) + ")");
            }
            out = v->get<bool>();
        }
    }

    /// A string naming one of `names`; `out` receives its index.
    void option(const std::string& key, double& out, const std::vector<const char*>& names) {
        if (const json* v = find(key)) {
            for (std::size_t i = 0; i < names.size(); ++i) {
                if (v->is_string() && v->get<std::string>() == names[i]) {
                    out = static_cast<double>(i);
                    return;
                }
            }
            std::string valid;
            for (const char* n : names) {
                valid += (valid.empty() ? "" : ", ") + std::string("\"") + n + "\"";
            }
            bad(field(key), "must be one of " + valid + " (got " + v->dump() + ")");
        }
    }

    template <class E> void choice(const std::string& key, E& out) {
        double index = static_cast<double>(out);
        option(key, index, {EnumNames<E>::names.begin(), EnumNames<E>::names.end()});
        out = static_cast<E>(index);
    }

    /// Call after reading every member.
    void refuseUnknown() const {
        for (auto it = m_object.begin(); it != m_object.end(); ++it) {
            if (m_known.count(it.key()) == 0) {
                bad(field(it.key()), "unknown field");
            }
        }
    }

private:
    const json& m_object;
    std::string m_path;
    std::set<std::string> m_known;
};

int lineOf(const std::string& text, std::size_t byte) {
    const std::size_t end = std::min(byte, text.size());
    int line = 1;
    for (std::size_t i = 0; i < end; ++i) {
        line += text[i] == '\n' ? 1 : 0;
    }
    return line;
}

/// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." without the id,
/// and with any byte >= 0x80 (which may be a piece of the invalid input) written as '?'.
std::string libraryMessage(const json::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    what = pos == std::string::npos ? what : what.substr(pos + 2);
    for (char& c : what) {
        c = static_cast<unsigned char>(c) >= 0x80 ? '?' : c;
    }
    return what;
}

/// The line of the n-th (1-based) occurrence of `key` as a key ("key" then ':'), 0 when it
/// is not found as written (a key spelled with escapes).
int keyLine(const std::string& text, const std::string& key, int n) {
    const std::string quoted = "\"" + key + "\"";
    for (std::size_t at = text.find(quoted); at != std::string::npos;
         at = text.find(quoted, at + 1)) {
        if (at > 0 && text[at - 1] == '\\') {
            continue; // inside a string
        }
        const std::size_t next = text.find_first_not_of(" \t\r\n", at + quoted.size());
        if (next != std::string::npos && text[next] == ':' && --n == 0) {
            return lineOf(text, at);
        }
    }
    return 0;
}

/// Parses with a callback that refuses duplicate keys and excessive nesting.
json parseStrict(const std::string& text) {
    struct Frame {
        std::set<std::string> keys;
    };
    std::vector<Frame> stack;
    std::string duplicate;
    std::map<std::string, int> keysSeen; // how often each key has appeared, for the line
    bool tooDeep = false;
    json::parser_callback_t cb = [&](int depth, json::parse_event_t event, json& parsed) {
        switch (event) {
        case json::parse_event_t::object_start:
            stack.emplace_back();
            [[fallthrough]];
        case json::parse_event_t::array_start:
            if (depth >= kMaxDesignNesting) {
                tooDeep = true;
                throw std::length_error("nesting");
            }
            break;
        case json::parse_event_t::object_end:
            if (!stack.empty()) {
                stack.pop_back();
            }
            break;
        case json::parse_event_t::key:
            ++keysSeen[parsed.get<std::string>()];
            if (!stack.empty() && !stack.back().keys.insert(parsed.get<std::string>()).second) {
                duplicate = parsed.get<std::string>();
                throw std::length_error("duplicate");
            }
            break;
        default:
            break;
        }
        return true;
    };
    try {
        return json::parse(text, cb);
    } catch (const json::parse_error& e) {
        // nlohmann's lexer checks UTF-8 in strings (RFC 3629: no overlong forms, surrogates or
        // code points past U+10FFFF), and no byte >= 0x80 is valid outside a string.
        const std::string what = libraryMessage(e);
        if (what.find("ill-formed UTF-8") != std::string::npos) {
            throw DesignFileError("not valid UTF-8 (byte " + std::to_string(e.byte) + ")", "",
                                  lineOf(text, e.byte));
        }
        throw DesignFileError("not valid JSON: " + what, "", lineOf(text, e.byte));
    } catch (const json::exception& e) { // e.g. out_of_range.406: number overflow
        throw DesignFileError("not valid JSON: " + libraryMessage(e), "", 0);
    } catch (const std::length_error&) {
        if (tooDeep) {
            throw DesignFileError(
                "nested deeper than " + std::to_string(kMaxDesignNesting) + " levels", "", 0);
        }
        throw DesignFileError("duplicate key \"" + duplicate + "\"", duplicate,
                              keyLine(text, duplicate, keysSeen[duplicate]));
    }
}

/// The JSON value of a scalar field.
ordered_json fieldJson(const FieldSpec& f, const DesignInput& in) {
    const double v = f.get(in);
    switch (f.type) {
    case FieldType::Integer:
        return static_cast<long long>(v);
    case FieldType::Boolean:
        return v != 0.0;
    case FieldType::Choice:
        return f.optionNames.at(static_cast<std::size_t>(v));
    case FieldType::Real:
        break;
    }
    return v;
}

/// "arm.mass" -> ("arm", "mass"); "period" -> ("", "period").
std::pair<std::string, std::string> splitKey(const std::string& key) {
    const auto dot = key.find('.');
    return dot == std::string::npos ? std::pair<std::string, std::string>{"", key}
                                    : std::pair{key.substr(0, dot), key.substr(dot + 1)};
}

/// Reads the table's fields that live in `object` (prefix "" for the top level).
void readFields(ObjectReader& r, const std::string& prefix, DesignInput& in) {
    for (const FieldSpec& f : designFields()) {
        const auto [object, member] = splitKey(f.key);
        if (object != prefix) {
            continue;
        }
        double v = f.get(in);
        switch (f.type) {
        case FieldType::Real:
            r.number(member, v);
            break;
        case FieldType::Integer: {
            int i = static_cast<int>(v);
            r.integer(member, i);
            v = i;
            break;
        }
        case FieldType::Boolean: {
            bool b = v != 0.0;
            r.boolean(member, b);
            v = b ? 1.0 : 0.0;
            break;
        }
        case FieldType::Choice:
            r.option(member, v, f.optionNames);
            break;
        }
        f.set(in, v);
    }
}

/// The nested objects of the table ("arm", "simulation"), in table order.
std::vector<std::string> fieldObjects() {
    std::vector<std::string> objects;
    for (const FieldSpec& f : designFields()) {
        const std::string object = splitKey(f.key).first;
        if (!object.empty() && std::find(objects.begin(), objects.end(), object) == objects.end()) {
            objects.push_back(object);
        }
    }
    return objects;
}

Disturbance readDisturbance(const json& value, const std::string& path) {
    ObjectReader r(value, path);
    Disturbance d;
    r.choice("kind", d.kind);
    if (d.isTorque()) {
        d.unit = DisturbanceUnit::NewtonMetres; // the default for a torque
    }
    r.number("time", d.time);
    r.number("size", d.size);
    r.choice("unit", d.unit);
    if (d.hasWidth()) {
        r.number("width", d.width);
    } else if (r.find("width")) {
        bad(r.field("width"),
            std::string("only a torque pulse has a width (this event is ") +
                (d.kind == DisturbanceKind::OutputJump ? "an output jump" : "a torque step") + ")");
    }
    r.refuseUnknown();
    return d;
}

void readDisturbances(const json& list, DesignInput& in) {
    if (!list.is_array()) {
        bad("disturbances", "must be an array (got " + typeName(list) + ")");
    }
    if (list.size() > limits::kMaxDisturbances) {
        bad("disturbances", "at most " + std::to_string(limits::kMaxDisturbances) +
                                " events are allowed (got " + std::to_string(list.size()) + ")");
    }
    in.disturbances.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
        in.disturbances.push_back(
            readDisturbance(list[i], "disturbances[" + std::to_string(i) + "]"));
    }
}

Requirement readRequirement(const json& value, const std::string& path) {
    ObjectReader r(value, path);
    Requirement q;
    for (const char* key : {"kind", "bound"}) { // no default: a guard must say what it guards
        if (!r.find(key)) {
            bad(r.field(key), "missing: a requirement has a kind and a bound");
        }
    }
    r.choice("kind", q.kind);
    r.number("bound", q.bound);
    if (q.kind == RequirementKind::DelayMargin) {
        r.boolean("inSamples", q.inSamples);
    } else if (r.find("inSamples")) {
        bad(r.field("inSamples"), std::string("only a delay margin is given in samples (this is ") +
                                      enumName(q.kind) + ")");
    }
    r.boolean("robust", q.robust);
    r.boolean("enabled", q.enabled);
    r.refuseUnknown();
    if (const std::string problem = requirementProblem(q); !problem.empty()) {
        bad(r.field("bound"), problem);
    }
    return q;
}

void readRequirements(const json& list, DesignInput& in) {
    if (!list.is_array()) {
        bad("requirements", "must be an array (got " + typeName(list) + ")");
    }
    if (list.size() > limits::kMaxRequirements) {
        bad("requirements", "at most " + std::to_string(limits::kMaxRequirements) +
                                " requirements are allowed (got " + std::to_string(list.size()) +
                                ")");
    }
    in.requirements.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
        in.requirements.push_back(
            readRequirement(list[i], "requirements[" + std::to_string(i) + "]"));
    }
}

/// Checks "format" and "version"; returns the version.
long long readHeader(ObjectReader& top) {
    const json* format = top.find("format");
    if (!format || !format->is_string() || format->get<std::string>() != kDesignFormatName) {
        bad("format", std::string("must be \"") + kDesignFormatName +
                          "\" (this is not an ArmTune design file)");
    }
    const json* version = top.find("version");
    if (!version) {
        bad("version", "missing: a design file says its format version (this ArmTune writes " +
                           std::to_string(kDesignFormatVersion) + ")");
    }
    if (!version->is_number_integer()) {
        bad("version",
            "must be a whole number, the format version (got " + typeName(*version) + ")");
    }
    const auto v = version->get<long long>();
    if (v > kDesignFormatVersion) {
        bad("version", "the file has format version " + std::to_string(v) +
                           ", newer than this ArmTune reads (" +
                           std::to_string(kDesignFormatVersion) + "); update ArmTune");
    }
    if (v < 1) {
        bad("version", "must be >= 1 (got " + std::to_string(v) + ")");
    }
    return v;
}

} // namespace

std::string designToJson(const DesignInput& in) {
    ordered_json j; // keys in the table's order, "format" and "version" first
    j["format"] = kDesignFormatName;
    j["version"] = kDesignFormatVersion;
    for (const FieldSpec& f : designFields()) {
        const auto [object, member] = splitKey(f.key);
        (object.empty() ? j : j[object])[member] = fieldJson(f, in);
    }
    j["disturbances"] = ordered_json::array();
    for (const Disturbance& d : in.disturbances) {
        ordered_json e = {{"kind", d.kind}, {"time", d.time}, {"size", d.size}, {"unit", d.unit}};
        if (d.hasWidth()) {
            e["width"] = d.width;
        }
        j["disturbances"].push_back(e);
    }
    j["requirements"] = ordered_json::array();
    for (const Requirement& q : in.requirements) {
        ordered_json e = {{"kind", q.kind}, {"bound", q.bound}};
        if (q.kind == RequirementKind::DelayMargin) {
            e["inSamples"] = q.inSamples;
        }
        e["robust"] = q.robust;
        e["enabled"] = q.enabled;
        j["requirements"].push_back(e);
    }
    return j.dump(2) + "\n";
}

DesignInput designFromJson(const std::string& text) {
    if (text.size() > kMaxDesignFileBytes) {
        throw DesignFileError(
            "larger than the limit of " + std::to_string(kMaxDesignFileBytes) + " bytes", "", 0);
    }
    const json j = parseStrict(text);
    DesignInput in;
    ObjectReader top(j, "");
    readHeader(top);
    readFields(top, "", in);
    for (const std::string& object : fieldObjects()) {
        if (const json* value = top.find(object)) {
            ObjectReader r(*value, object);
            readFields(r, object, in);
            r.refuseUnknown();
        }
    }
    if (const json* list = top.find("disturbances")) {
        readDisturbances(*list, in);
    }
    if (const json* list = top.find("requirements")) {
        readRequirements(*list, in);
    }
    top.refuseUnknown();

    const std::vector<ValidationIssue> issues = validate(in);
    if (!issues.empty()) {
        throw DesignFileError(describe(issues), issues.front().field, 0);
    }
    return in;
}

DesignInput readDesignFile(const std::string& path) {
    std::string text;
    try {
        text = readFileLimited(path, kMaxDesignFileBytes);
    } catch (const std::runtime_error& e) {
        throw DesignFileError(e.what(), "", 0);
    }
    try {
        return designFromJson(text);
    } catch (const DesignFileError& e) {
        std::string where = path;
        if (e.line() > 0) {
            where += ":" + std::to_string(e.line());
        }
        throw DesignFileError(where + ": " + e.what(), e.field(), e.line());
    }
}

void writeDesignFile(const std::string& path, const DesignInput& input) {
    writeFileAtomically(path, designToJson(input));
}

} // namespace armtune
