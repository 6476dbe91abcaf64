#include "design_file.h"

#include "atomic_file.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <vector>

namespace armtune {

using nlohmann::json;

namespace {

const char* linearizationName(Linearization l) {
    return l == Linearization::AtSetpoint ? "setpoint" : "theta0";
}
const char* holdingName(HoldingTorque h) {
    return h == HoldingTorque::LinearModel ? "linear-model" : "real-arm";
}
const char* unitName(DisturbanceUnit u) {
    switch (u) {
    case DisturbanceUnit::FractionOfSetpoint:
        return "fraction";
    case DisturbanceUnit::Radians:
        return "rad";
    case DisturbanceUnit::NewtonMetres:
        return "N m";
    }
    return "fraction";
}
const char* kindName(DisturbanceKind k) {
    switch (k) {
    case DisturbanceKind::OutputJump:
        return "output";
    case DisturbanceKind::TorqueStep:
        return "torque-step";
    case DisturbanceKind::TorquePulse:
        return "torque-pulse";
    }
    return "output";
}

[[noreturn]] void bad(const std::string& field, const std::string& what) {
    throw DesignFileError(field + ": " + what, field, 0);
}

std::string typeName(const json& j) {
    return j.is_number() ? "a number" : std::string("a ") + j.type_name();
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

    template <class E>
    void choice(const std::string& key, E& out, std::initializer_list<std::pair<const char*, E>> options) {
        if (const json* v = find(key)) {
            std::string valid;
            for (const auto& [name, value] : options) {
                if (v->is_string() && v->get<std::string>() == name) {
                    out = value;
                    return;
                }
                valid += (valid.empty() ? "" : ", ") + std::string("\"") + name + "\"";
            }
            bad(field(key), "must be one of " + valid + " (got " + v->dump() + ")");
        }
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

/// The offset of the first byte that is not part of well-formed UTF-8, or npos.
std::size_t invalidUtf8(const std::string& text) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    std::size_t i = 0;
    while (i < n) {
        const unsigned c = p[i];
        std::size_t len = 0;
        unsigned min = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            len = 2;
            min = 0x80;
        } else if ((c & 0xF0) == 0xE0) {
            len = 3;
            min = 0x800;
        } else if ((c & 0xF8) == 0xF0) {
            len = 4;
            min = 0x10000;
        } else {
            return i;
        }
        if (i + len > n) {
            return i;
        }
        unsigned code = c & (0x7F >> len);
        for (std::size_t k = 1; k < len; ++k) {
            if ((p[i + k] & 0xC0) != 0x80) {
                return i;
            }
            code = (code << 6) | (p[i + k] & 0x3F);
        }
        if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
            return i; // overlong, out of range or a surrogate
        }
        i += len;
    }
    return std::string::npos;
}

/// Parses with a callback that refuses duplicate keys and excessive nesting.
json parseStrict(const std::string& text) {
    struct Frame {
        std::set<std::string> keys;
    };
    std::vector<Frame> stack;
    std::string duplicate;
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
        std::string what = e.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> keep the
        // part after the id.
        const auto pos = what.find("] ");
        what = pos == std::string::npos ? what : what.substr(pos + 2);
        throw DesignFileError("not valid JSON: " + what, "", lineOf(text, e.byte));
    } catch (const json::exception& e) { // e.g. out_of_range.406: number overflow
        std::string what = e.what();
        const auto pos = what.find("] ");
        what = pos == std::string::npos ? what : what.substr(pos + 2);
        throw DesignFileError("not valid JSON: " + what, "", 0);
    } catch (const std::length_error&) {
        if (tooDeep) {
            throw DesignFileError("nested deeper than " + std::to_string(kMaxDesignNesting) +
                                      " levels",
                                  "", 0);
        }
        throw DesignFileError("duplicate key \"" + duplicate + "\"", duplicate, 0);
    }
}

} // namespace

std::string designToJson(const DesignInput& in) {
    nlohmann::ordered_json j; // keys in this order, "format" and "version" first
    j["format"] = kDesignFormatName;
    j["version"] = kDesignFormatVersion;
    j["arm"] = {{"mass", in.arm.mass},
                {"length", in.arm.length},
                {"gravity", in.arm.gravity},
                {"damping", in.arm.damping}};
    j["linearization"] = linearizationName(in.linearization);
    j["theta0"] = in.theta0;
    j["period"] = in.period;
    j["setpoint"] = in.setpoint;
    j["q1"] = in.q1;
    j["q2"] = in.q2;
    j["r"] = in.r;
    j["horizon"] = in.horizon;
    j["holdingTorque"] = holdingName(in.holdingTorque);
    const SimulationOptions& s = in.simulation;
    j["simulation"] = {{"duration", s.duration},
                       {"substeps", s.substeps},
                       {"limitTorque", s.limitTorque},
                       {"maxTorque", s.maxTorque},
                       {"initialAngle", s.initialAngle},
                       {"initialVelocity", s.initialVelocity}};
    j["disturbances"] = nlohmann::ordered_json::array();
    for (const Disturbance& d : in.disturbances) {
        nlohmann::ordered_json e = {{"kind", kindName(d.kind)},
                                    {"time", d.time},
                                    {"size", d.size},
                                    {"unit", unitName(d.unit)}};
        if (d.kind == DisturbanceKind::TorquePulse) {
            e["width"] = d.width;
        }
        j["disturbances"].push_back(e);
    }
    return j.dump(2) + "\n";
}

DesignInput designFromJson(const std::string& text) {
    if (text.size() > kMaxDesignFileBytes) {
        throw DesignFileError("larger than the limit of " + std::to_string(kMaxDesignFileBytes) +
                                  " bytes",
                              "", 0);
    }
    const std::size_t badByte = invalidUtf8(text);
    if (badByte != std::string::npos) {
        throw DesignFileError("not valid UTF-8 (byte " + std::to_string(badByte + 1) + ")", "",
                              lineOf(text, badByte));
    }
    const json j = parseStrict(text);
    DesignInput in;
    ObjectReader top(j, "");
    const json* format = top.find("format");
    if (!format || !format->is_string() || format->get<std::string>() != kDesignFormatName) {
        bad("format", std::string("must be \"") + kDesignFormatName +
                          "\" (this is not an ArmTune design file)");
    }
    const json* version = top.find("version");
    if (!version || !version->is_number_integer()) {
        bad("version", "must be a whole number (the format version)");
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

    if (const json* arm = top.find("arm")) {
        ObjectReader r(*arm, "arm");
        r.number("mass", in.arm.mass);
        r.number("length", in.arm.length);
        r.number("gravity", in.arm.gravity);
        r.number("damping", in.arm.damping);
        r.refuseUnknown();
    }
    top.choice("linearization", in.linearization,
               {{"setpoint", Linearization::AtSetpoint}, {"theta0", Linearization::AtTheta0}});
    top.number("theta0", in.theta0);
    top.number("period", in.period);
    top.number("setpoint", in.setpoint);
    top.number("q1", in.q1);
    top.number("q2", in.q2);
    top.number("r", in.r);
    top.integer("horizon", in.horizon);
    top.choice("holdingTorque", in.holdingTorque,
               {{"linear-model", HoldingTorque::LinearModel}, {"real-arm", HoldingTorque::RealArm}});
    if (const json* sim = top.find("simulation")) {
        ObjectReader r(*sim, "simulation");
        SimulationOptions& s = in.simulation;
        r.number("duration", s.duration);
        r.integer("substeps", s.substeps);
        r.boolean("limitTorque", s.limitTorque);
        r.number("maxTorque", s.maxTorque);
        r.number("initialAngle", s.initialAngle);
        r.number("initialVelocity", s.initialVelocity);
        r.refuseUnknown();
    }
    if (const json* list = top.find("disturbances")) {
        if (!list->is_array()) {
            bad("disturbances", "must be an array (got " + typeName(*list) + ")");
        }
        if (list->size() > limits::kMaxDisturbances) {
            bad("disturbances", "at most " + std::to_string(limits::kMaxDisturbances) +
                                    " events are allowed (got " + std::to_string(list->size()) +
                                    ")");
        }
        in.disturbances.clear();
        for (std::size_t i = 0; i < list->size(); ++i) {
            ObjectReader r((*list)[i], "disturbances[" + std::to_string(i) + "]");
            Disturbance d;
            r.choice("kind", d.kind,
                     {{"output", DisturbanceKind::OutputJump},
                      {"torque-step", DisturbanceKind::TorqueStep},
                      {"torque-pulse", DisturbanceKind::TorquePulse}});
            if (d.isTorque()) {
                d.unit = DisturbanceUnit::NewtonMetres; // the default for a torque
            }
            r.number("time", d.time);
            r.number("size", d.size);
            r.choice("unit", d.unit,
                     {{"fraction", DisturbanceUnit::FractionOfSetpoint},
                      {"rad", DisturbanceUnit::Radians},
                      {"N m", DisturbanceUnit::NewtonMetres}});
            r.number("width", d.width);
            r.refuseUnknown();
            in.disturbances.push_back(d);
        }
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
