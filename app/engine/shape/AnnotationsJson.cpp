#include "shape/AnnotationsJson.h"

#include "core/Error.h"
#include "core/Quoted.h"
#include "io/AtomicFile.h"
#include "shape/SidecarFiles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

namespace zm {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// Strict reader over one JSON object: remembers its path for messages and which keys
/// were consumed, so leftover keys can be reported as unknown.
class ObjectReader {
public:
    ObjectReader(const json& object, std::string path, const std::string& file)
        : object_(object), path_(std::move(path)), file_(file) {
        if (!object_.is_object()) fail("expected an object");
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(file_, (path_.empty() ? std::string() : path_ + ": ") + problem);
    }
    std::string childPath(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }

    const json* find(const std::string& key) {
        seen_.insert(key);
        auto it = object_.find(key);
        return it == object_.end() ? nullptr : &*it;
    }
    const json& require(const std::string& key) {
        const json* v = find(key);
        if (!v) fail("missing required key \"" + key + "\"");
        return *v;
    }

    std::string string(const std::string& key, const std::string& fallback, bool required = false) {
        const json* v = required ? &require(key) : find(key);
        if (!v) return fallback;
        if (!v->is_string()) ObjectReader::failAt(file_, childPath(key), "expected a string");
        return v->get<std::string>();
    }
    bool boolean(const std::string& key, bool fallback) {
        const json* v = find(key);
        if (!v) return fallback;
        if (!v->is_boolean()) failAt(file_, childPath(key), "expected true or false");
        return v->get<bool>();
    }

    /// After reading: every key not consumed (and not an "x-" extension) is an error.
    void rejectUnknownKeys() const {
        for (auto it = object_.begin(); it != object_.end(); ++it) {
            const std::string& key = it.key();
            if (seen_.count(key) || key.rfind("x-", 0) == 0) continue;
            fail("unknown key " + quote(key));
        }
    }

    [[noreturn]] static void failAt(const std::string& file, const std::string& path,
                                    const std::string& problem) {
        throw InputError(file, path + ": " + problem);
    }

private:
    const json& object_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> seen_;
};

int parseIntKey(const std::string& key, const std::string& file, const std::string& path) {
    try {
        std::size_t used = 0;
        int v = std::stoi(key, &used);
        if (used == key.size() && v >= 0) return v;
    } catch (const std::exception&) {
    }
    ObjectReader::failAt(file, path, "key " + quote(key) + " is not a non-negative integer");
}

int intValue(const json& v, const std::string& file, const std::string& path) {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > INT32_MAX)
        ObjectReader::failAt(file, path, "expected a non-negative integer");
    return v.get<int>();
}

std::vector<int> intList(const json& v, const std::string& file, const std::string& path) {
    if (!v.is_array()) ObjectReader::failAt(file, path, "expected an array of integers");
    std::vector<int> out;
    for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(intValue(v[i], file, path + "[" + std::to_string(i) + "]"));
    return out;
}

int parseAxisName(const json& v, const std::string& file, const std::string& path) {
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s == "x" || s == "y" || s == "z") return s[0] - 'x';
    }
    ObjectReader::failAt(file, path, "expected \"x\", \"y\" or \"z\"");
}

VdrLabel parseVdr(const json& v, const std::string& file, const std::string& path) {
    ObjectReader r(v, path, file);
    VdrLabel label;
    const std::string zone = r.string("zone", "", true);
    if (zone == "free") label.zone = VdrLabel::Zone::Free;
    else if (zone == "restricted") label.zone = VdrLabel::Zone::Restricted;
    else ObjectReader::failAt(file, path + ".zone", "expected \"free\" or \"restricted\"");
    const json& d = r.require("distance");
    if (d.is_string() && d.get<std::string>() == "inf") {
        label.distance = std::numeric_limits<double>::infinity();
    } else if (d.is_number() && std::isfinite(d.get<double>()) && d.get<double>() > 0) {
        label.distance = d.get<double>();
    } else {
        ObjectReader::failAt(file, path + ".distance", "expected a positive number or \"inf\"");
    }
    r.rejectUnknownKeys();
    return label;
}

json vdrToJson(const VdrLabel& label) {
    json j;
    j["zone"] = label.zone == VdrLabel::Zone::Free ? "free" : "restricted";
    if (label.infinite()) j["distance"] = "inf";
    else j["distance"] = label.distance;
    return j;
}

Skeleton parseInlineSkeleton(ObjectReader& r, const std::string& file) {
    Skeleton s;
    const json& joints = r.require("joints");
    const std::string jp = r.childPath("joints");
    if (!joints.is_array()) ObjectReader::failAt(file, jp, "expected an array of [x, y, z]");
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const json& p = joints[i];
        const std::string pp = jp + "[" + std::to_string(i) + "]";
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
            !p[2].is_number())
            ObjectReader::failAt(file, pp, "expected [x, y, z]");
        s.joints.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
        if (!s.joints.back().allFinite()) ObjectReader::failAt(file, pp, "non-finite coordinate");
    }
    const json& bones = r.require("bones");
    const std::string bp = r.childPath("bones");
    if (!bones.is_array()) ObjectReader::failAt(file, bp, "expected an array of [parent, child]");
    for (std::size_t i = 0; i < bones.size(); ++i) {
        const std::string pp = bp + "[" + std::to_string(i) + "]";
        std::vector<int> pair = intList(bones[i], file, pp);
        if (pair.size() != 2 || pair[0] >= s.jointCount() || pair[1] >= s.jointCount() ||
            pair[0] == pair[1])
            ObjectReader::failAt(file, pp, "expected [parent, child], two distinct joint indices");
        s.bones.push_back(Bone{pair[0], pair[1]});
    }
    return s;
}

/// The "deformer" object of a plugin's type, as JSON text in file order (the document is
/// read again as ordered JSON: the strict reader above sorts keys).
PluginDeformerSpec pluginDeformerBlock(const std::string& text, const std::string& type, const std::string& file) {
    const bool idLike = !type.empty() && type.size() <= 64 && std::all_of(type.begin(), type.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    });
    if (!idLike)
        ObjectReader::failAt(file, "deformer.type",
                             "expected \"lbs\", \"ffd\" or a plugin's deformer id (letters, digits, - _ .), got " +
                                 quote(type));
    const auto root = nlohmann::ordered_json::parse(text);
    return PluginDeformerSpec{type, root.at("deformer").dump()};
}

}  // namespace

ShapeAnnotations parseAnnotationsJson(const std::string& text, const std::string& file,
                                      const std::string& baseDir, bool loadFiles) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
        // nlohmann's message carries the byte position; keep it short and one line.
        std::string what = e.what();
        auto p = what.find("parse error");
        throw InputError(file, "invalid JSON (" + (p == std::string::npos ? what : what.substr(p)) + ")");
    }
    ObjectReader r(root, "", file);
    ShapeAnnotations a;

    const std::string format = r.string("format", "zoomorph-shape");
    if (format != "zoomorph-shape")
        ObjectReader::failAt(file, "format", "expected \"zoomorph-shape\"");
    if (const json* v = r.find("version")) {
        a.formatVersion = intValue(*v, file, "version");
        if (a.formatVersion > ShapeAnnotations::kFormatVersion)
            ObjectReader::failAt(file, "version",
                                 "version " + std::to_string(a.formatVersion) +
                                     " is newer than this Zoomorph understands (" +
                                     std::to_string(ShapeAnnotations::kFormatVersion) + ")");
        if (a.formatVersion < 1) ObjectReader::failAt(file, "version", "must be at least 1");
    }
    a.name = r.string("name", "");
    a.category = r.string("category", "");
    try {
        a.role = parseRole(r.string("role", "", true));
    } catch (const InputError& e) {
        ObjectReader::failAt(file, "role", e.what());
    }
    try {
        a.up = UpAxis::parse(r.string("up", "+y"));
    } catch (const InputError& e) {
        ObjectReader::failAt(file, "up", e.what());
    }
    if (const json* tags = r.find("tags")) {
        if (!tags->is_array()) ObjectReader::failAt(file, "tags", "expected an array of strings");
        for (const json& t : *tags) {
            if (!t.is_string()) ObjectReader::failAt(file, "tags", "expected an array of strings");
            a.tags.push_back(t.get<std::string>());
        }
    }

    if (const json* segs = r.find("segments")) {
        if (!segs->is_object()) ObjectReader::failAt(file, "segments", "expected an object keyed by segment id");
        for (auto it = segs->begin(); it != segs->end(); ++it) {
            const std::string path = "segments." + it.key();
            const int id = parseIntKey(it.key(), file, "segments");
            ObjectReader s(it.value(), path, file);
            SegmentInfo info;
            info.name = s.string("name", "");
            if (const json* v = s.find("vdr")) info.vdr = parseVdr(*v, file, path + ".vdr");
            info.salient = s.boolean("salient", false);
            s.rejectUnknownKeys();
            a.segments[id] = info;
        }
    }

    if (const json* faces = r.find("faceOverrides")) {
        if (!faces->is_object()) ObjectReader::failAt(file, "faceOverrides", "expected an object keyed by face index");
        for (auto it = faces->begin(); it != faces->end(); ++it) {
            const std::string path = "faceOverrides." + it.key();
            const int face = parseIntKey(it.key(), file, "faceOverrides");
            ObjectReader o(it.value(), path, file);
            FaceOverride fo;
            if (const json* v = o.find("vdr")) fo.vdr = parseVdr(*v, file, path + ".vdr");
            if (const json* v = o.find("salient")) {
                if (!v->is_boolean()) ObjectReader::failAt(file, path + ".salient", "expected true or false");
                fo.salient = v->get<bool>();
            }
            o.rejectUnknownKeys();
            a.faceOverrides[face] = fo;
        }
    }

    if (const json* d = r.find("deformer")) {
        ObjectReader dr(*d, "deformer", file);
        const std::string type = dr.string("type", "", true);
        if (type == "lbs") {
            LbsDeformerSpec lbs;
            lbs.skeletonFile = dr.string("skeleton", "");
            lbs.weightsFile = dr.string("weights", "");
            if (lbs.skeletonFile.empty()) {
                lbs.skeleton = parseInlineSkeleton(dr, file);
            } else if (dr.find("joints") || dr.find("bones")) {
                dr.fail("give either \"skeleton\" (a .tgf file) or inline \"joints\"/\"bones\", not both");
            }
            std::vector<std::string> jointNames;
            if (const json* names = dr.find("jointNames")) {
                if (!names->is_array())
                    ObjectReader::failAt(file, "deformer.jointNames", "expected an array of strings");
                for (const json& n : *names) {
                    if (!n.is_string())
                        ObjectReader::failAt(file, "deformer.jointNames", "expected an array of strings");
                    jointNames.push_back(n.get<std::string>());
                }
            }
            if (loadFiles) {
                auto resolve = [&](const std::string& f) { return (fs::path(baseDir) / f).string(); };
                if (!lbs.skeletonFile.empty()) lbs.skeleton = readTgf(resolve(lbs.skeletonFile));
                if (!lbs.weightsFile.empty()) lbs.weights = readDmat(resolve(lbs.weightsFile));
                if (lbs.weights.size() && lbs.weights.cols() != lbs.skeleton.boneCount())
                    dr.fail("weights have " + std::to_string(lbs.weights.cols()) +
                            " columns but the skeleton has " +
                            std::to_string(lbs.skeleton.boneCount()) + " bones");
            }
            if (!jointNames.empty() && (loadFiles || lbs.skeletonFile.empty())) {
                if (jointNames.size() != lbs.skeleton.joints.size())
                    ObjectReader::failAt(file, "deformer.jointNames",
                                         "expected one name per joint (" +
                                             std::to_string(lbs.skeleton.jointCount()) + ")");
                lbs.skeleton.jointNames = std::move(jointNames);
            }
            a.lbs = std::move(lbs);
        } else if (type == "ffd") {
            FfdDeformerSpec ffd;
            std::vector<int> dims = intList(dr.require("lattice"), file, "deformer.lattice");
            if (dims.size() != 3 || *std::min_element(dims.begin(), dims.end()) < 2 ||
                *std::max_element(dims.begin(), dims.end()) > 64)
                ObjectReader::failAt(file, "deformer.lattice",
                                     "expected [nx, ny, nz], each between 2 and 64");
            ffd.nx = dims[0];
            ffd.ny = dims[1];
            ffd.nz = dims[2];
            a.ffd = ffd;
        } else {
            // A plugin's deformer (SDK 1.3): its keys are the plugin's business, so they are
            // not checked here; the plugin reads the block in bind().
            a.pluginDeformer = pluginDeformerBlock(text, type, file);
        }
        if (!a.pluginDeformer) dr.rejectUnknownKeys();
    }

    if (const json* c = r.find("constraints")) {
        ObjectReader cr(*c, "constraints", file);
        if (const json* groups = cr.find("sharedTransform")) {
            if (!groups->is_array())
                ObjectReader::failAt(file, "constraints.sharedTransform", "expected an array of segment-id arrays");
            for (std::size_t i = 0; i < groups->size(); ++i)
                a.constraints.sharedTransformGroups.push_back(
                    intList((*groups)[i], file, "constraints.sharedTransform[" + std::to_string(i) + "]"));
        }
        if (const json* eq = cr.find("equalScale")) {
            if (!eq->is_array())
                ObjectReader::failAt(file, "constraints.equalScale", "expected an array of objects");
            for (std::size_t i = 0; i < eq->size(); ++i) {
                const std::string path = "constraints.equalScale[" + std::to_string(i) + "]";
                ObjectReader er((*eq)[i], path, file);
                EqualScaleConstraint e;
                e.segments = intList(er.require("segments"), file, path + ".segments");
                const json& axes = er.require("axes");
                if (!axes.is_array()) ObjectReader::failAt(file, path + ".axes", "expected an array of axis names");
                for (std::size_t k = 0; k < axes.size(); ++k)
                    e.axes.push_back(parseAxisName(axes[k], file, path + ".axes[" + std::to_string(k) + "]"));
                er.rejectUnknownKeys();
                a.constraints.equalScales.push_back(e);
            }
        }
        cr.rejectUnknownKeys();
    }
    r.rejectUnknownKeys();
    if ((a.lbs ? 1 : 0) + (a.ffd ? 1 : 0) + (a.pluginDeformer ? 1 : 0) > 1)
        ObjectReader::failAt(file, "deformer", "a shape has one deformer");
    return a;
}

ShapeAnnotations readAnnotationsJson(const std::string& path, bool loadFiles) {
    const std::string dir = fs::path(path).parent_path().string();
    return parseAnnotationsJson(readFileToString(path), path, dir, loadFiles);
}

std::string annotationsToJson(const ShapeAnnotations& a, const std::string& stem) {
    // ordered_json keeps the documented key order, which makes files diff-friendly.
    nlohmann::ordered_json j;
    j["format"] = "zoomorph-shape";
    j["version"] = ShapeAnnotations::kFormatVersion;
    if (!a.name.empty()) j["name"] = a.name;
    j["role"] = toString(a.role);
    if (!a.category.empty()) j["category"] = a.category;
    if (!a.tags.empty()) j["tags"] = a.tags;
    j["up"] = a.up.toString();
    auto& segs = j["segments"] = nlohmann::ordered_json::object();
    for (const auto& [id, info] : a.segments) {
        nlohmann::ordered_json s;
        s["name"] = info.name;
        s["vdr"] = vdrToJson(info.vdr);
        s["salient"] = info.salient;
        segs[std::to_string(id)] = s;
    }
    if (!a.faceOverrides.empty()) {
        auto& faces = j["faceOverrides"];
        for (const auto& [face, fo] : a.faceOverrides) {
            nlohmann::ordered_json o = nlohmann::ordered_json::object();
            if (fo.vdr) o["vdr"] = vdrToJson(*fo.vdr);
            if (fo.salient) o["salient"] = *fo.salient;
            faces[std::to_string(face)] = o;
        }
    }
    if (a.lbs) {
        nlohmann::ordered_json d;
        d["type"] = "lbs";
        if (!stem.empty()) {
            d["skeleton"] = stem + ".tgf";
            if (a.lbs->weights.size()) d["weights"] = stem + "-weights.dmat";
        } else {
            if (!a.lbs->skeletonFile.empty()) d["skeleton"] = a.lbs->skeletonFile;
            if (!a.lbs->weightsFile.empty()) d["weights"] = a.lbs->weightsFile;
            if (a.lbs->skeletonFile.empty()) {
                auto& joints = d["joints"] = nlohmann::ordered_json::array();
                for (const Vec3& p : a.lbs->skeleton.joints) joints.push_back({p.x(), p.y(), p.z()});
                auto& bones = d["bones"] = nlohmann::ordered_json::array();
                for (const Bone& b : a.lbs->skeleton.bones) bones.push_back({b.parent, b.child});
            }
        }
        if (!a.lbs->skeleton.jointNames.empty())
            d["jointNames"] = a.lbs->skeleton.jointNames;
        j["deformer"] = d;
    } else if (a.ffd) {
        j["deformer"] = {{"type", "ffd"}, {"lattice", {a.ffd->nx, a.ffd->ny, a.ffd->nz}}};
    } else if (a.pluginDeformer) {
        j["deformer"] = nlohmann::ordered_json::parse(a.pluginDeformer->json);  // verbatim
    }
    if (!a.constraints.empty()) {
        nlohmann::ordered_json c;
        if (!a.constraints.sharedTransformGroups.empty())
            c["sharedTransform"] = a.constraints.sharedTransformGroups;
        if (!a.constraints.equalScales.empty()) {
            auto& eq = c["equalScale"] = nlohmann::ordered_json::array();
            for (const auto& e : a.constraints.equalScales) {
                std::vector<std::string> axes;
                for (int ax : e.axes) axes.push_back(std::string(1, static_cast<char>('x' + ax)));
                eq.push_back({{"segments", e.segments}, {"axes", axes}});
            }
        }
        j["constraints"] = c;
    }
    return j.dump(2) + "\n";
}

void writeAnnotationsJson(const std::string& path, const ShapeAnnotations& a) {
    const std::string text = annotationsToJson(a);
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace zm
