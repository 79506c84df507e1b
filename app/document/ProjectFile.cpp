#include "document/ProjectFile.h"

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "document/TermSettings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSet>
#include <QtEndian>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace zm::doc {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("zm::doc::ProjectFile", text); }

// ---- writing

QJsonValue distanceValue(double d) {
    return std::isinf(d) ? QJsonValue(QStringLiteral("inf")) : QJsonValue(d);
}

QString zoneText(VdrLabel::Zone z) {
    return z == VdrLabel::Zone::Restricted ? QStringLiteral("restricted") : QStringLiteral("free");
}

QString encodeVertices(const std::vector<Vec3>& v);

/// An accepted suggestion's deformer (the mesh file has no sidecar for it): the skeleton's
/// joints (base64 float64) and bones, the weights (vertices × bones, base64 float64,
/// column-major), the FFD lattice size, or a plugin deformer's block (SDK 1.3: kind
/// "plugin", its type, and the block's JSON text as a string, kept byte for byte).
QJsonObject deformerToJson(const ShapeAnnotations& a) {
    QJsonObject d;
    if (a.lbs) {
        d.insert(QStringLiteral("kind"), QStringLiteral("lbs"));
        d.insert(QStringLiteral("jointCount"), a.lbs->skeleton.jointCount());
        d.insert(QStringLiteral("joints"), encodeVertices(a.lbs->skeleton.joints));
        QJsonArray bones;
        for (const Bone& b : a.lbs->skeleton.bones) bones.append(QJsonArray{b.parent, b.child});
        d.insert(QStringLiteral("bones"), bones);
        const SkinningWeights& w = a.lbs->weights;
        d.insert(QStringLiteral("weightRows"), static_cast<int>(w.rows()));
        d.insert(QStringLiteral("weightCols"), static_cast<int>(w.cols()));
        QByteArray bytes(static_cast<qsizetype>(w.size()) * static_cast<qsizetype>(sizeof(double)), Qt::Uninitialized);
        auto* out = reinterpret_cast<uchar*>(bytes.data());
        for (Eigen::Index i = 0; i < w.size(); ++i, out += sizeof(double)) qToLittleEndian<double>(w.data()[i], out);
        d.insert(QStringLiteral("weights"), QString::fromLatin1(bytes.toBase64()));
    } else if (a.ffd) {
        d.insert(QStringLiteral("kind"), QStringLiteral("ffd"));
        d.insert(QStringLiteral("lattice"), QJsonArray{a.ffd->nx, a.ffd->ny, a.ffd->nz});
    } else if (a.pluginDeformer) {
        d.insert(QStringLiteral("kind"), QStringLiteral("plugin"));
        d.insert(QStringLiteral("type"), QString::fromStdString(a.pluginDeformer->type));
        d.insert(QStringLiteral("block"), QString::fromStdString(a.pluginDeformer->json));
    }
    return d;
}

/// Role, up, segments, face overrides and (when given) the per-face segments and the
/// deformer: what a shape's entry and a saved suggestion share.
QJsonObject annotationsToJson(const ShapeAnnotations& a, const std::vector<int>* faceSegments, bool withDeformer) {
    QJsonObject o;
    o.insert(QStringLiteral("role"), QString::fromStdString(toString(a.role)));
    o.insert(QStringLiteral("up"), QString::fromStdString(a.up.toString()));
    QJsonArray segments;
    for (const auto& [id, info] : a.segments) {
        QJsonObject seg;
        seg.insert(QStringLiteral("id"), id);
        seg.insert(QStringLiteral("name"), QString::fromStdString(info.name));
        seg.insert(QStringLiteral("zone"), zoneText(info.vdr.zone));
        seg.insert(QStringLiteral("distance"), distanceValue(info.vdr.distance));
        seg.insert(QStringLiteral("salient"), info.salient);
        segments.append(seg);
    }
    o.insert(QStringLiteral("segments"), segments);
    if (!a.faceOverrides.empty()) {
        QJsonArray overrides;
        for (const auto& [face, ov] : a.faceOverrides) {
            QJsonObject fo;
            fo.insert(QStringLiteral("face"), face);
            if (ov.vdr) {
                fo.insert(QStringLiteral("zone"), zoneText(ov.vdr->zone));
                fo.insert(QStringLiteral("distance"), distanceValue(ov.vdr->distance));
            }
            if (ov.salient) fo.insert(QStringLiteral("salient"), *ov.salient);
            overrides.append(fo);
        }
        o.insert(QStringLiteral("faceOverrides"), overrides);
    }
    if (faceSegments && !faceSegments->empty()) {
        QJsonArray faces;
        for (int seg : *faceSegments) faces.append(seg);
        o.insert(QStringLiteral("faceSegments"), faces);
    }
    if (withDeformer) o.insert(QStringLiteral("deformer"), deformerToJson(a));
    return o;
}

/// A pending suggestion (AnnotationSuggestion.h): its annotations as a shape's, and what the
/// Suggestion panel shows about them.
QJsonObject suggestionToJson(const AnnotationSuggestion& s) {
    QJsonObject o = annotationsToJson(s.annotations, &s.faceSegments, s.annotations.hasDeformer());
    o.insert(QStringLiteral("upEstimated"), s.upEstimated);
    o.insert(QStringLiteral("upConfidence"), s.upConfidence);
    o.insert(QStringLiteral("namingMethod"), s.namingMethod);
    o.insert(QStringLiteral("labelReferences"), s.labelReferences);
    o.insert(QStringLiteral("salientSegments"), QJsonArray::fromStringList(s.salient));
    o.insert(QStringLiteral("salientByMeshSaliency"), s.salientByMeshSaliency);
    QJsonArray saliency;
    for (const auto& [segment, value] : s.saliency) saliency.append(QJsonArray{segment, value});
    o.insert(QStringLiteral("saliency"), saliency);
    o.insert(QStringLiteral("rigged"), s.rigged);
    o.insert(QStringLiteral("messages"), QJsonArray::fromStringList(s.messages));
    o.insert(QStringLiteral("seconds"), s.seconds);
    return o;
}

QJsonObject shapeToJson(const ProjectShape& p, const QString& projectDir) {
    const zm::Shape& s = *p.shape;
    QJsonObject o = annotationsToJson(s.annotations, p.segmentationEdited && s.segmented() ? &s.faceSegments : nullptr,
                                      p.deformerEdited);
    o.insert(QStringLiteral("id"), p.id);
    QJsonObject src;
    if (p.source.isLibrary()) {
        src.insert(QStringLiteral("library"), p.source.name);
    } else {
        src.insert(QStringLiteral("file"), p.source.path);
        if (!projectDir.isEmpty()) src.insert(QStringLiteral("relative"), QDir(projectDir).relativeFilePath(p.source.path));
    }
    o.insert(QStringLiteral("source"), src);
    o.insert(QStringLiteral("name"), QString::fromStdString(s.name));
    if (p.suggestion) o.insert(QStringLiteral("suggestion"), suggestionToJson(*p.suggestion));
    return o;
}

QJsonValue energyValue(double e) { return std::isfinite(e) ? QJsonValue(e) : QJsonValue(QStringLiteral("inf")); }

// Mesh arrays as base64 of little-endian float64 (vertices) and int32 (faces): exact and
// a third of the size of JSON numbers.
QString encodeVertices(const std::vector<Vec3>& v) {
    QByteArray bytes(static_cast<qsizetype>(v.size() * 3 * sizeof(double)), Qt::Uninitialized);
    auto* out = reinterpret_cast<uchar*>(bytes.data());
    for (const Vec3& p : v)
        for (int k = 0; k < 3; ++k, out += sizeof(double)) qToLittleEndian<double>(p[k], out);
    return QString::fromLatin1(bytes.toBase64());
}

QString encodeFaces(const std::vector<Tri>& f) {
    QByteArray bytes(static_cast<qsizetype>(f.size() * 3 * sizeof(qint32)), Qt::Uninitialized);
    auto* out = reinterpret_cast<uchar*>(bytes.data());
    for (const Tri& t : f)
        for (int k = 0; k < 3; ++k, out += sizeof(qint32)) qToLittleEndian<qint32>(t[k], out);
    return QString::fromLatin1(bytes.toBase64());
}

QJsonArray pinsToJson(const std::vector<std::pair<int, Vec3>>& pins) {
    QJsonArray a;
    for (const auto& [h, p] : pins) {
        QJsonObject pin;
        pin.insert(QStringLiteral("handle"), h);
        pin.insert(QStringLiteral("position"), QJsonArray{p.x(), p.y(), p.z()});
        a.append(pin);
    }
    return a;
}

QJsonArray animalsToJson(const std::vector<AnimalReport>& animals) {
    QJsonArray a;
    for (const AnimalReport& r : animals) {
        QJsonObject o;
        o.insert(QStringLiteral("animal"), r.id);
        o.insert(QStringLiteral("name"), r.name);
        o.insert(QStringLiteral("afterSearch"), energyValue(r.searchedEnergy));
        o.insert(QStringLiteral("afterRefinement"), energyValue(r.refinedEnergy));
        o.insert(QStringLiteral("generations"), r.generations);
        o.insert(QStringLiteral("correspondence"), r.correspondence);
        const QJsonDocument config = QJsonDocument::fromJson(r.configuration.toUtf8());
        o.insert(QStringLiteral("configuration"), config.isObject() ? QJsonValue(config.object()) : QJsonValue());
        a.append(o);
    }
    return a;
}

/// design.terms: per term id, "enabled" (when set) and the changed "parameters".
QJsonObject termsToJson(const ProjectContents& c) {
    QJsonObject terms;
    for (auto it = c.termsEnabled.cbegin(); it != c.termsEnabled.cend(); ++it) {
        QJsonObject t;
        t.insert(QStringLiteral("enabled"), it.value());
        terms.insert(it.key(), t);
    }
    for (auto it = c.termParameters.cbegin(); it != c.termParameters.cend(); ++it) {
        if (it->isEmpty()) continue;
        QJsonObject params;
        for (auto p = it->cbegin(); p != it->cend(); ++p) params.insert(p.key(), p.value());
        QJsonObject t = terms.value(it.key()).toObject();
        t.insert(QStringLiteral("parameters"), params);
        terms.insert(it.key(), t);
    }
    return terms;
}

QJsonObject resultToJson(const DesignResult& r) {
    QJsonObject o;
    o.insert(QStringLiteral("base"), r.baseId);
    o.insert(QStringLiteral("animal"), r.animalId);
    o.insert(QStringLiteral("baseName"), r.baseName);
    o.insert(QStringLiteral("animalName"), r.animalName);
    o.insert(QStringLiteral("seed"), QString::number(r.seed));
    o.insert(QStringLiteral("generations"), r.generations);
    o.insert(QStringLiteral("evaluations"), r.evaluations);
    QJsonObject energy;
    energy.insert(QStringLiteral("afterSearch"), energyValue(r.searchedEnergy));
    energy.insert(QStringLiteral("afterRefinement"), energyValue(r.refinedEnergy));
    o.insert(QStringLiteral("energy"), energy);
    QJsonArray history;
    for (double e : r.history) history.append(energyValue(e));
    o.insert(QStringLiteral("history"), history);
    o.insert(QStringLiteral("voxelSize"), r.voxelSize);
    o.insert(QStringLiteral("seconds"), r.seconds);
    o.insert(QStringLiteral("problems"), QJsonArray::fromStringList(r.problems));
    const QJsonDocument config = QJsonDocument::fromJson(r.configuration.toUtf8());
    o.insert(QStringLiteral("configuration"), config.isObject() ? QJsonValue(config.object()) : QJsonValue());
    if (!r.origin.isEmpty()) o.insert(QStringLiteral("origin"), r.origin);
    if (!r.quality.isEmpty()) o.insert(QStringLiteral("quality"), r.quality);
    if (!r.animals.empty()) o.insert(QStringLiteral("animals"), animalsToJson(r.animals));
    if (!r.pins.empty()) o.insert(QStringLiteral("pins"), pinsToJson(r.pins));
    if (!r.handleEdges.empty()) {
        QJsonArray edges;
        for (const auto& [a, b] : r.handleEdges) edges.append(QJsonArray{a, b});
        o.insert(QStringLiteral("handleEdges"), edges);
    }
    // The engine's design report, the same JSON as `zoomorph design --report` (as a Qt object:
    // its keys come back sorted, the values the same).
    const QJsonDocument report = QJsonDocument::fromJson(QByteArray::fromStdString(r.reportJson));
    if (report.isObject()) o.insert(QStringLiteral("report"), report.object());
    QJsonObject mesh;
    mesh.insert(QStringLiteral("vertexCount"), r.mesh.vertexCount());
    mesh.insert(QStringLiteral("faceCount"), r.mesh.faceCount());
    mesh.insert(QStringLiteral("vertices"), encodeVertices(r.mesh.vertices));
    mesh.insert(QStringLiteral("faces"), encodeFaces(r.mesh.faces));
    o.insert(QStringLiteral("mesh"), mesh);
    return o;
}

// ---- reading, with the JSON path in every message

/// Messages are one line: ids, names and keys quoted from the file may hold control
/// characters (Qt's JSON parser accepts a raw newline in a string; found by fuzz_project).
QString oneLine(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        if (c == QLatin1Char('\n')) out += QStringLiteral("\\n");
        else if (c == QLatin1Char('\r')) out += QStringLiteral("\\r");
        else if (c == QLatin1Char('\t')) out += QStringLiteral("\\t");
        else if (c.unicode() < 0x20 || c.unicode() == 0x7f) out += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
        else out += c;
    }
    return out;
}

class Reader {
public:
    explicit Reader(QString file) : file_(std::move(file)) {}
    [[noreturn]] void fail(const QString& path, const QString& problem) const {
        throw InputError(file_.toStdString(), oneLine(path.isEmpty() ? problem : path + QStringLiteral(": ") + problem).toStdString());
    }
    QJsonObject object(const QJsonValue& v, const QString& path) const {
        if (!v.isObject()) fail(path, tr("expected an object"));
        return v.toObject();
    }
    QJsonArray array(const QJsonValue& v, const QString& path) const {
        if (!v.isArray()) fail(path, tr("expected an array"));
        return v.toArray();
    }
    QString string(const QJsonValue& v, const QString& path) const {
        if (!v.isString()) fail(path, tr("expected a string"));
        return v.toString();
    }
    bool boolean(const QJsonValue& v, const QString& path) const {
        if (!v.isBool()) fail(path, tr("expected true or false"));
        return v.toBool();
    }
    double number(const QJsonValue& v, const QString& path) const {
        if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(path, tr("expected a number"));
        return v.toDouble();
    }
    int integer(const QJsonValue& v, const QString& path) const {
        const double d = number(v, path);
        if (d != std::floor(d) || std::abs(d) > 2e9) fail(path, tr("expected an integer"));
        return static_cast<int>(d);
    }
    double distance(const QJsonValue& v, const QString& path) const {
        if (v.isString() && v.toString() == QLatin1String("inf")) return std::numeric_limits<double>::infinity();
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < 0)
            fail(path, tr("expected a non-negative number or \"inf\""));
        return v.toDouble();
    }
    VdrLabel::Zone zone(const QJsonValue& v, const QString& path) const {
        const QString z = string(v, path);
        if (z == QLatin1String("free")) return VdrLabel::Zone::Free;
        if (z == QLatin1String("restricted")) return VdrLabel::Zone::Restricted;
        fail(path, tr("expected \"free\" or \"restricted\""));
    }
    double energy(const QJsonValue& v, const QString& path) const {
        if (v.isString() && v.toString() == QLatin1String("inf")) return std::numeric_limits<double>::infinity();
        return number(v, path);
    }
    /// Base64 text decoding to exactly `bytes` bytes.
    QByteArray binary(const QJsonValue& v, const QString& path, qsizetype bytes) const {
        const auto decoded = QByteArray::fromBase64Encoding(string(v, path).toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
        if (!decoded) fail(path, tr("is not valid base64"));
        if (decoded.decoded.size() != bytes)
            fail(path, tr("holds %1 bytes, expected %2").arg(decoded.decoded.size()).arg(bytes));
        return decoded.decoded;
    }
    const QString& file() const { return file_; }

private:
    QString file_;
};

QString at(const QString& path, const QString& key) { return path.isEmpty() ? key : path + QLatin1Char('.') + key; }
QString at(const QString& path, qsizetype index) { return path + QStringLiteral("[%1]").arg(index); }

/// A plugin deformer's block: the type, and the block's text, which must be a JSON object
/// whose "type" is that type.
PluginDeformerSpec pluginDeformerFromJson(const Reader& r, const QJsonObject& d, const QString& path) {
    const QString tp = at(path, QStringLiteral("type")), bp = at(path, QStringLiteral("block"));
    const QString type = r.string(d.value(QStringLiteral("type")), tp);
    if (type.isEmpty() || type == QLatin1String("lbs") || type == QLatin1String("ffd"))
        r.fail(tp, tr("expected a plugin deformer's id"));
    const QString text = r.string(d.value(QStringLiteral("block")), bp);
    QJsonParseError error;
    const QJsonDocument block = QJsonDocument::fromJson(text.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !block.isObject())
        r.fail(bp, tr("is not the JSON text of an object (%1)").arg(error.error != QJsonParseError::NoError ? error.errorString() : tr("not an object")));
    if (block.object().value(QStringLiteral("type")).toString() != type)
        r.fail(bp, tr("has a \"type\" other than \"%1\"").arg(type));
    return {type.toStdString(), text.toStdString()};
}

/// Reads deformerToJson's object into shape.annotations (sizes checked against the mesh).
void deformerFromJson(const Reader& r, const QJsonObject& d, const QString& path, zm::Shape& shape) {
    const QString kind = r.string(d.value(QStringLiteral("kind")), at(path, QStringLiteral("kind")));
    if (kind == QLatin1String("ffd")) {
        const QString lp = at(path, QStringLiteral("lattice"));
        const QJsonArray l = r.array(d.value(QStringLiteral("lattice")), lp);
        if (l.size() != 3) r.fail(lp, tr("expected three lattice sizes"));
        FfdDeformerSpec ffd;
        int* n[3] = {&ffd.nx, &ffd.ny, &ffd.nz};
        for (int k = 0; k < 3; ++k) {
            *n[k] = r.integer(l.at(k), at(lp, k));
            if (*n[k] < 2 || *n[k] > 64) r.fail(at(lp, k), tr("expected a lattice size from 2 to 64"));
        }
        shape.annotations.clearDeformer();
        shape.annotations.ffd = ffd;
        return;
    }
    if (kind == QLatin1String("plugin")) {
        shape.annotations.clearDeformer();
        shape.annotations.pluginDeformer = pluginDeformerFromJson(r, d, path);
        return;
    }
    if (kind != QLatin1String("lbs"))
        r.fail(at(path, QStringLiteral("kind")), tr("expected \"lbs\", \"ffd\" or \"plugin\", got \"%1\"").arg(kind));
    LbsDeformerSpec lbs;
    const int nj = r.integer(d.value(QStringLiteral("jointCount")), at(path, QStringLiteral("jointCount")));
    if (nj < 2 || nj > 100000) r.fail(at(path, QStringLiteral("jointCount")), tr("expected 2 to 100000 joints"));
    const QByteArray jb = r.binary(d.value(QStringLiteral("joints")), at(path, QStringLiteral("joints")),
                                   static_cast<qsizetype>(nj) * 3 * static_cast<qsizetype>(sizeof(double)));
    const auto* jin = reinterpret_cast<const uchar*>(jb.constData());
    lbs.skeleton.joints.resize(static_cast<std::size_t>(nj));
    for (int j = 0; j < nj; ++j)
        for (int k = 0; k < 3; ++k, jin += sizeof(double)) {
            const double x = qFromLittleEndian<double>(jin);
            if (!std::isfinite(x)) r.fail(at(path, QStringLiteral("joints")), tr("joint %1 is not finite").arg(j));
            lbs.skeleton.joints[static_cast<std::size_t>(j)][k] = x;
        }
    const QString bp = at(path, QStringLiteral("bones"));
    const QJsonArray bones = r.array(d.value(QStringLiteral("bones")), bp);
    if (bones.isEmpty()) r.fail(bp, tr("expected at least one bone"));
    for (qsizetype i = 0; i < bones.size(); ++i) {
        const QJsonArray b = r.array(bones.at(i), at(bp, i));
        if (b.size() != 2) r.fail(at(bp, i), tr("expected [parent, child]"));
        Bone bone{r.integer(b.at(0), at(at(bp, i), qsizetype(0))), r.integer(b.at(1), at(at(bp, i), qsizetype(1)))};
        if (bone.parent < 0 || bone.parent >= nj || bone.child < 0 || bone.child >= nj || bone.parent == bone.child)
            r.fail(at(bp, i), tr("joins joints %1 and %2 (the skeleton has %3)").arg(bone.parent).arg(bone.child).arg(nj));
        lbs.skeleton.bones.push_back(bone);
    }
    const int rows = r.integer(d.value(QStringLiteral("weightRows")), at(path, QStringLiteral("weightRows")));
    const int cols = r.integer(d.value(QStringLiteral("weightCols")), at(path, QStringLiteral("weightCols")));
    if (rows != shape.mesh.vertexCount() || cols != lbs.skeleton.boneCount())
        r.fail(at(path, QStringLiteral("weights")), tr("are %1 × %2 but the mesh has %3 vertices and the skeleton %4 bones "
                                                       "(did the mesh file change?)")
                                                        .arg(rows).arg(cols).arg(shape.mesh.vertexCount()).arg(lbs.skeleton.boneCount()));
    const QByteArray wb = r.binary(d.value(QStringLiteral("weights")), at(path, QStringLiteral("weights")),
                                   static_cast<qsizetype>(rows) * cols * static_cast<qsizetype>(sizeof(double)));
    lbs.weights.resize(rows, cols);
    const auto* win = reinterpret_cast<const uchar*>(wb.constData());
    for (Eigen::Index i = 0; i < lbs.weights.size(); ++i, win += sizeof(double)) {
        const double x = qFromLittleEndian<double>(win);
        if (!std::isfinite(x)) r.fail(at(path, QStringLiteral("weights")), tr("weight %1 is not finite").arg(i));
        lbs.weights.data()[i] = x;
    }
    shape.annotations.clearDeformer();
    shape.annotations.lbs = std::move(lbs);
}

/// Reads annotationsToJson's keys into shape (sizes checked against its mesh); keys that are
/// missing leave shape as it is.
void annotationsFromJson(const Reader& r, const QJsonObject& o, const QString& path, zm::Shape& shape,
                         bool* segmentationRead, bool* deformerRead) {
    if (o.contains(QStringLiteral("role"))) {
        const QString role = r.string(o.value(QStringLiteral("role")), at(path, QStringLiteral("role")));
        if (role == QLatin1String("base")) shape.annotations.role = ShapeRole::Base;
        else if (role == QLatin1String("animal")) shape.annotations.role = ShapeRole::Animal;
        else r.fail(at(path, QStringLiteral("role")), tr("expected \"base\" or \"animal\""));
    }
    if (o.contains(QStringLiteral("up"))) {
        const QString up = r.string(o.value(QStringLiteral("up")), at(path, QStringLiteral("up")));
        try {
            shape.annotations.up = UpAxis::parse(up.toStdString());
        } catch (const std::exception&) {
            r.fail(at(path, QStringLiteral("up")), tr("expected an axis such as \"+y\" or \"-z\""));
        }
    }
    if (o.contains(QStringLiteral("faceSegments"))) {
        const QString fp = at(path, QStringLiteral("faceSegments"));
        const QJsonArray faces = r.array(o.value(QStringLiteral("faceSegments")), fp);
        if (faces.size() != shape.mesh.faceCount())
            r.fail(fp, tr("has %1 entries but the mesh has %2 faces (did the mesh file change?)")
                           .arg(faces.size())
                           .arg(shape.mesh.faceCount()));
        shape.faceSegments.resize(static_cast<std::size_t>(faces.size()));
        for (qsizetype i = 0; i < faces.size(); ++i) {
            const int seg = r.integer(faces.at(i), at(fp, i));
            if (seg < 0) r.fail(at(fp, i), tr("expected a segment id >= 0"));
            shape.faceSegments[static_cast<std::size_t>(i)] = seg;
        }
        if (segmentationRead) *segmentationRead = true;
    }
    if (o.contains(QStringLiteral("segments"))) {
        const QString sp = at(path, QStringLiteral("segments"));
        const QJsonArray segs = r.array(o.value(QStringLiteral("segments")), sp);
        std::map<int, SegmentInfo> segments;
        for (qsizetype i = 0; i < segs.size(); ++i) {
            const QString ep = at(sp, i);
            const QJsonObject so = r.object(segs.at(i), ep);
            const int id = r.integer(so.value(QStringLiteral("id")), at(ep, QStringLiteral("id")));
            if (segments.count(id)) r.fail(at(ep, QStringLiteral("id")), tr("segment %1 appears twice").arg(id));
            SegmentInfo info;
            if (so.contains(QStringLiteral("name")))
                info.name = r.string(so.value(QStringLiteral("name")), at(ep, QStringLiteral("name"))).toStdString();
            if (so.contains(QStringLiteral("zone"))) info.vdr.zone = r.zone(so.value(QStringLiteral("zone")), at(ep, QStringLiteral("zone")));
            if (so.contains(QStringLiteral("distance")))
                info.vdr.distance = r.distance(so.value(QStringLiteral("distance")), at(ep, QStringLiteral("distance")));
            if (so.contains(QStringLiteral("salient")))
                info.salient = r.boolean(so.value(QStringLiteral("salient")), at(ep, QStringLiteral("salient")));
            segments.emplace(id, info);
        }
        shape.annotations.segments = std::move(segments);
    }
    if (o.contains(QStringLiteral("faceOverrides"))) {
        const QString op = at(path, QStringLiteral("faceOverrides"));
        const QJsonArray list = r.array(o.value(QStringLiteral("faceOverrides")), op);
        std::map<int, FaceOverride> overrides;
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QString ep = at(op, i);
            const QJsonObject fo = r.object(list.at(i), ep);
            const int face = r.integer(fo.value(QStringLiteral("face")), at(ep, QStringLiteral("face")));
            if (face < 0 || face >= shape.mesh.faceCount())
                r.fail(at(ep, QStringLiteral("face")), tr("face %1 does not exist (the mesh has %2 faces)")
                                                           .arg(face)
                                                           .arg(shape.mesh.faceCount()));
            FaceOverride ov;
            if (fo.contains(QStringLiteral("zone")) || fo.contains(QStringLiteral("distance"))) {
                VdrLabel l;
                if (fo.contains(QStringLiteral("zone"))) l.zone = r.zone(fo.value(QStringLiteral("zone")), at(ep, QStringLiteral("zone")));
                if (fo.contains(QStringLiteral("distance")))
                    l.distance = r.distance(fo.value(QStringLiteral("distance")), at(ep, QStringLiteral("distance")));
                ov.vdr = l;
            }
            if (fo.contains(QStringLiteral("salient")))
                ov.salient = r.boolean(fo.value(QStringLiteral("salient")), at(ep, QStringLiteral("salient")));
            overrides[face] = ov;
        }
        shape.annotations.faceOverrides = std::move(overrides);
    }
    if (o.contains(QStringLiteral("deformer"))) {
        deformerFromJson(r, r.object(o.value(QStringLiteral("deformer")), at(path, QStringLiteral("deformer"))),
                         at(path, QStringLiteral("deformer")), shape);
        if (deformerRead) *deformerRead = true;
    }
}

/// A saved suggestion of `shape` (suggestionToJson). A suggestion is a proposal: one that does
/// not read (damaged, or written for another mesh) is dropped with a warning naming the file
/// and the JSON path, and the project opens without it.
std::shared_ptr<const AnnotationSuggestion> suggestionFromJson(const Reader& r, const QJsonObject& shapeObject,
                                                               const QString& shapePath, const zm::Shape& shape,
                                                               QStringList& warnings) {
    const QString path = at(shapePath, QStringLiteral("suggestion"));
    try {
        const QJsonObject o = r.object(shapeObject.value(QStringLiteral("suggestion")), path);
        zm::Shape suggested;
        suggested.mesh = shape.mesh;  // the sizes are checked against the shape's mesh
        annotationsFromJson(r, o, path, suggested, nullptr, nullptr);
        if (suggested.faceSegments.size() != static_cast<std::size_t>(shape.mesh.faceCount()))
            r.fail(at(path, QStringLiteral("faceSegments")), tr("expected one segment per face (%1)").arg(shape.mesh.faceCount()));
        AnnotationSuggestion s;
        s.faceSegments = std::move(suggested.faceSegments);
        s.annotations = std::move(suggested.annotations);
        auto optional = [&](const char* key, auto read) {
            if (o.contains(QLatin1String(key))) read(o.value(QLatin1String(key)), at(path, QLatin1String(key)));
        };
        optional("upEstimated", [&](const QJsonValue& v, const QString& p) { s.upEstimated = r.boolean(v, p); });
        optional("upConfidence", [&](const QJsonValue& v, const QString& p) { s.upConfidence = r.number(v, p); });
        optional("namingMethod", [&](const QJsonValue& v, const QString& p) { s.namingMethod = r.string(v, p); });
        optional("labelReferences", [&](const QJsonValue& v, const QString& p) { s.labelReferences = r.integer(v, p); });
        auto strings = [&](const QJsonValue& v, const QString& p) {
            QStringList out;
            const QJsonArray a = r.array(v, p);
            for (qsizetype i = 0; i < a.size(); ++i) out << r.string(a.at(i), at(p, i));
            return out;
        };
        optional("salientSegments", [&](const QJsonValue& v, const QString& p) { s.salient = strings(v, p); });
        optional("salientByMeshSaliency", [&](const QJsonValue& v, const QString& p) { s.salientByMeshSaliency = r.boolean(v, p); });
        optional("saliency", [&](const QJsonValue& v, const QString& p) {
            const QJsonArray a = r.array(v, p);
            for (qsizetype i = 0; i < a.size(); ++i) {
                const QJsonArray pair = r.array(a.at(i), at(p, i));
                if (pair.size() != 2) r.fail(at(p, i), tr("expected [segment, saliency]"));
                s.saliency[r.integer(pair.at(0), at(at(p, i), qsizetype(0)))] = r.number(pair.at(1), at(at(p, i), qsizetype(1)));
            }
        });
        optional("rigged", [&](const QJsonValue& v, const QString& p) { s.rigged = r.boolean(v, p); });
        optional("messages", [&](const QJsonValue& v, const QString& p) { s.messages = strings(v, p); });
        optional("seconds", [&](const QJsonValue& v, const QString& p) { s.seconds = r.number(v, p); });
        return std::make_shared<const AnnotationSuggestion>(std::move(s));
    } catch (const InputError& e) {
        warnings << tr("%1 (the suggested annotation was dropped; the shape and its own annotations are kept)")
                        .arg(QString::fromUtf8(e.what()));
        return nullptr;
    }
}

ProjectShape shapeFromJson(const Reader& r, const QJsonObject& o, const QString& path, const QString& projectDir,
                           const ShapeResolver& resolver, QStringList& warnings) {
    ProjectShape p;
    p.id = r.string(o.value(QStringLiteral("id")), at(path, QStringLiteral("id")));
    if (p.id.isEmpty()) r.fail(at(path, QStringLiteral("id")), tr("must not be empty"));

    const QString srcPath = at(path, QStringLiteral("source"));
    const QJsonObject src = r.object(o.value(QStringLiteral("source")), srcPath);
    if (src.contains(QStringLiteral("library"))) {
        p.source = ShapeSource::library(r.string(src.value(QStringLiteral("library")), at(srcPath, QStringLiteral("library"))));
    } else if (src.contains(QStringLiteral("file"))) {
        QString file = r.string(src.value(QStringLiteral("file")), at(srcPath, QStringLiteral("file")));
        // Prefer the relative path when the project and its meshes were moved together.
        if (src.contains(QStringLiteral("relative")) && !projectDir.isEmpty()) {
            const QString rel = QDir(projectDir).absoluteFilePath(
                r.string(src.value(QStringLiteral("relative")), at(srcPath, QStringLiteral("relative"))));
            if (QFileInfo::exists(rel)) file = QDir::cleanPath(rel);
        }
        p.source = ShapeSource::file(file);
    } else {
        r.fail(srcPath, tr("expected \"library\" or \"file\""));
    }

    zm::Shape shape;
    try {
        shape = resolver(p.source);
    } catch (const std::exception& e) {
        r.fail(srcPath, tr("cannot load %1: %2").arg(p.source.display(), QString::fromUtf8(e.what())));
    }

    if (o.contains(QStringLiteral("name")))
        shape.name = r.string(o.value(QStringLiteral("name")), at(path, QStringLiteral("name"))).toStdString();
    annotationsFromJson(r, o, path, shape, &p.segmentationEdited, &p.deformerEdited);
    if (o.contains(QStringLiteral("suggestion"))) p.suggestion = suggestionFromJson(r, o, path, shape, warnings);
    p.shape = std::make_shared<zm::Shape>(std::move(shape));
    return p;
}

/// [[a, b], ...]: handle index pairs (not negative, distinct; checked against the handles when drawn).
std::vector<std::array<int, 2>> handleEdgesFromJson(const Reader& r, const QJsonValue& v, const QString& path) {
    std::vector<std::array<int, 2>> edges;
    const QJsonArray a = r.array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QJsonArray e = r.array(a.at(i), at(path, i));
        if (e.size() != 2) r.fail(at(path, i), tr("expected [handle, handle]"));
        const int h0 = r.integer(e.at(0), at(at(path, i), qsizetype(0))), h1 = r.integer(e.at(1), at(at(path, i), qsizetype(1)));
        if (h0 < 0 || h1 < 0 || h0 == h1) r.fail(at(path, i), tr("expected two distinct handle indices"));
        edges.push_back({h0, h1});
    }
    return edges;
}

std::vector<std::pair<int, Vec3>> pinsFromJson(const Reader& r, const QJsonValue& v, const QString& path) {
    std::vector<std::pair<int, Vec3>> pins;
    const QJsonArray a = r.array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString pp = at(path, i);
        const QJsonObject pin = r.object(a.at(i), pp);
        const int h = r.integer(pin.value(QStringLiteral("handle")), at(pp, QStringLiteral("handle")));
        if (h < 0) r.fail(at(pp, QStringLiteral("handle")), tr("must not be negative"));
        const QString xp = at(pp, QStringLiteral("position"));
        const QJsonArray x = r.array(pin.value(QStringLiteral("position")), xp);
        if (x.size() != 3) r.fail(xp, tr("expected three numbers"));
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = r.number(x.at(k), at(xp, k));
        if (!p.allFinite()) r.fail(xp, tr("expected finite numbers"));
        pins.emplace_back(h, p);
    }
    return pins;
}

std::vector<AnimalReport> animalsFromJson(const Reader& r, const QJsonValue& v, const QString& path, const QSet<QString>& ids) {
    std::vector<AnimalReport> out;
    const QJsonArray a = r.array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString ap = at(path, i);
        const QJsonObject o = r.object(a.at(i), ap);
        AnimalReport rep;
        rep.id = r.string(o.value(QStringLiteral("animal")), at(ap, QStringLiteral("animal")));
        if (!ids.contains(rep.id))
            r.fail(at(ap, QStringLiteral("animal")), tr("refers to shape \"%1\", which the project does not have").arg(rep.id));
        rep.name = r.string(o.value(QStringLiteral("name")), at(ap, QStringLiteral("name")));
        rep.searchedEnergy = r.energy(o.value(QStringLiteral("afterSearch")), at(ap, QStringLiteral("afterSearch")));
        rep.refinedEnergy = r.energy(o.value(QStringLiteral("afterRefinement")), at(ap, QStringLiteral("afterRefinement")));
        rep.generations = r.integer(o.value(QStringLiteral("generations")), at(ap, QStringLiteral("generations")));
        rep.correspondence = r.string(o.value(QStringLiteral("correspondence")), at(ap, QStringLiteral("correspondence")));
        const QJsonValue config = o.value(QStringLiteral("configuration"));
        if (config.isObject()) rep.configuration = QString::fromUtf8(QJsonDocument(config.toObject()).toJson(QJsonDocument::Compact));
        out.push_back(std::move(rep));
    }
    return out;
}

/// The term settings, read leniently (ProjectFile.h): every entry that cannot be read is
/// reported in `warnings` and left out (its default applies), the rest is read on. Term ids
/// are not checked here (the plugins are not known): a term's settings are kept whichever
/// plugins are loaded.
void termSettingsFromJson(const Reader& r, const QJsonObject& design, ProjectContents& c, QStringList& warnings) {
    const auto lenient = [&](const std::function<void()>& read) {
        try {
            read();
        } catch (const InputError& e) {
            warnings << QString::fromUtf8(e.what()) + tr(" (ignored: the default is used)");
        }
    };
    const auto termId = [&](const QString& id, const QString& path) {
        if (id.isEmpty()) r.fail(path, tr("an energy term id must not be empty"));
    };
    if (design.contains(QStringLiteral("weights")))
        lenient([&] {
            const QString wp = QStringLiteral("design.weights");
            const QJsonObject w = r.object(design.value(QStringLiteral("weights")), wp);
            for (auto it = w.constBegin(); it != w.constEnd(); ++it)
                lenient([&] {
                    const QString p = at(wp, it.key());
                    termId(it.key(), p);
                    const double v = r.number(it.value(), p);
                    if (v < 0 || v > kMaxWeight)
                        r.fail(p, tr("a weight must lie between 0 and %1, not %2").arg(kMaxWeight).arg(v));
                    c.weights.insert(it.key(), v);
                });
        });
    if (design.contains(QStringLiteral("terms")))
        lenient([&] {
            const QString tsp = QStringLiteral("design.terms");
            const QJsonObject terms = r.object(design.value(QStringLiteral("terms")), tsp);
            for (auto it = terms.constBegin(); it != terms.constEnd(); ++it)
                lenient([&] {
                    const QString id = it.key(), tp = at(tsp, id);
                    termId(id, tp);
                    const QJsonObject t = r.object(it.value(), tp);
                    if (t.contains(QStringLiteral("enabled")))
                        lenient([&] { c.termsEnabled.insert(id, r.boolean(t.value(QStringLiteral("enabled")), at(tp, QStringLiteral("enabled")))); });
                    if (t.contains(QStringLiteral("parameters")))
                        lenient([&] {
                            const QString pp = at(tp, QStringLiteral("parameters"));
                            const QJsonObject params = r.object(t.value(QStringLiteral("parameters")), pp);
                            for (auto p = params.constBegin(); p != params.constEnd(); ++p)
                                lenient([&] {
                                    const QString vp = at(pp, p.key());
                                    if (p.key().isEmpty()) r.fail(vp, tr("a parameter name must not be empty"));
                                    const double v = r.number(p.value(), vp);  // before the entry is made
                                    c.termParameters[id].insert(p.key(), v);
                                });
                        });
                });
        });
}

/// The run settings in design (RunSettings.h), read leniently like the term settings: a
/// missing key keeps its default; a value of the wrong type or out of range is reported in
/// `warnings` (file and JSON path) and keeps its default; the other settings are read on.
void runSettingsFromJson(const Reader& r, const QJsonObject& design, RunSettings& run, QStringList& warnings) {
    const auto lenient = [&](RunSetting which, const std::function<void(const QJsonValue&, const QString&)>& read) {
        const QString key = runSettingKey(which);
        if (!design.contains(key)) return;
        try {
            read(design.value(key), at(QStringLiteral("design"), key));
        } catch (const InputError& e) {
            warnings << QString::fromUtf8(e.what()) + tr(" (ignored: the default is used)");
        }
    };
    const auto integer = [&](const QJsonValue& v, const QString& path, int lo, int hi) {
        const int x = r.integer(v, path);
        if (x < lo || x > hi) r.fail(path, tr("must lie between %1 and %2, not %3").arg(lo).arg(hi).arg(x));
        return x;
    };
    lenient(RunSetting::ProxyFaces, [&](const QJsonValue& v, const QString& p) {
        run.proxyFaces = integer(v, p, RunSettings::kMinProxyFaces, RunSettings::kMaxProxyFaces);
    });
    lenient(RunSetting::Generations, [&](const QJsonValue& v, const QString& p) {
        run.generations = integer(v, p, 0, RunSettings::kMaxGenerations);
    });
    lenient(RunSetting::Seed, [&](const QJsonValue& v, const QString& p) { run.seed = integer(v, p, 0, RunSettings::kMaxSeed); });
    lenient(RunSetting::PlacementsCompete,
            [&](const QJsonValue& v, const QString& p) { run.placementsCompete = r.boolean(v, p); });
    lenient(RunSetting::LimbAlignment, [&](const QJsonValue& v, const QString& p) {
        const QString value = r.string(v, p);
        if (!RunSettings::isLimbAlignment(value)) r.fail(p, tr("must be best, on or off, not %1").arg(value));
        run.limbAlignment = value;
    });
    lenient(RunSetting::AutomaticRemovals,
            [&](const QJsonValue& v, const QString& p) { run.automaticRemovals = r.boolean(v, p); });
    lenient(RunSetting::RemoveBaseSegments, [&](const QJsonValue& v, const QString& p) {
        const QJsonArray a = r.array(v, p);
        QList<int> ids;  // all or nothing: a half-read list would remove other segments than saved
        for (qsizetype i = 0; i < a.size(); ++i) {
            const int id = r.integer(a.at(i), at(p, i));
            if (!ids.contains(id)) ids << id;
        }
        std::sort(ids.begin(), ids.end());
        run.removeBaseSegments = ids;
    });
}

QJsonObject runSettingsToJson(const RunSettings& run, QJsonObject design) {
    design.insert(runSettingKey(RunSetting::ProxyFaces), run.proxyFaces);
    design.insert(runSettingKey(RunSetting::Generations), run.generations);
    design.insert(runSettingKey(RunSetting::Seed), run.seed);
    design.insert(runSettingKey(RunSetting::PlacementsCompete), run.placementsCompete);
    design.insert(runSettingKey(RunSetting::LimbAlignment), run.limbAlignment);
    design.insert(runSettingKey(RunSetting::AutomaticRemovals), run.automaticRemovals);
    QJsonArray remove;
    for (int id : run.removeBaseSegments) remove.append(id);
    design.insert(runSettingKey(RunSetting::RemoveBaseSegments), remove);
    return design;
}

std::shared_ptr<const DesignResult> resultFromJson(const Reader& r, const QJsonObject& o, const QString& path,
                                                  const QSet<QString>& ids) {
    auto res = std::make_shared<DesignResult>();
    auto shapeId = [&](const char* key) {
        const QString id = r.string(o.value(QLatin1String(key)), at(path, QLatin1String(key)));
        if (!ids.contains(id))
            r.fail(at(path, QLatin1String(key)), tr("refers to shape \"%1\", which the project does not have").arg(id));
        return id;
    };
    res->baseId = shapeId("base");
    res->animalId = shapeId("animal");
    res->baseName = r.string(o.value(QStringLiteral("baseName")), at(path, QStringLiteral("baseName")));
    res->animalName = r.string(o.value(QStringLiteral("animalName")), at(path, QStringLiteral("animalName")));
    bool seedOk = false;
    res->seed = r.string(o.value(QStringLiteral("seed")), at(path, QStringLiteral("seed"))).toULongLong(&seedOk);
    if (!seedOk) r.fail(at(path, QStringLiteral("seed")), tr("expected a non-negative integer in a string"));
    res->generations = r.integer(o.value(QStringLiteral("generations")), at(path, QStringLiteral("generations")));
    res->evaluations = r.integer(o.value(QStringLiteral("evaluations")), at(path, QStringLiteral("evaluations")));
    const QString ep = at(path, QStringLiteral("energy"));
    const QJsonObject energy = r.object(o.value(QStringLiteral("energy")), ep);
    res->searchedEnergy = r.energy(energy.value(QStringLiteral("afterSearch")), at(ep, QStringLiteral("afterSearch")));
    res->refinedEnergy = r.energy(energy.value(QStringLiteral("afterRefinement")), at(ep, QStringLiteral("afterRefinement")));
    const QString hp = at(path, QStringLiteral("history"));
    const QJsonArray history = r.array(o.value(QStringLiteral("history")), hp);
    for (qsizetype i = 0; i < history.size(); ++i) res->history.push_back(r.energy(history.at(i), at(hp, i)));
    res->voxelSize = r.number(o.value(QStringLiteral("voxelSize")), at(path, QStringLiteral("voxelSize")));
    res->seconds = r.number(o.value(QStringLiteral("seconds")), at(path, QStringLiteral("seconds")));
    const QString pp = at(path, QStringLiteral("problems"));
    const QJsonArray problems = r.array(o.value(QStringLiteral("problems")), pp);
    for (qsizetype i = 0; i < problems.size(); ++i) res->problems << r.string(problems.at(i), at(pp, i));
    const QJsonValue config = o.value(QStringLiteral("configuration"));
    if (config.isObject()) res->configuration = QString::fromUtf8(QJsonDocument(config.toObject()).toJson(QJsonDocument::Compact));
    else if (!config.isNull()) r.fail(at(path, QStringLiteral("configuration")), tr("expected an object"));
    // Optional (format 1 files before several animals and pose constraints lack them).
    if (o.contains(QStringLiteral("origin"))) res->origin = r.string(o.value(QStringLiteral("origin")), at(path, QStringLiteral("origin")));
    if (o.contains(QStringLiteral("quality"))) res->quality = r.string(o.value(QStringLiteral("quality")), at(path, QStringLiteral("quality")));
    if (o.contains(QStringLiteral("animals")))
        res->animals = animalsFromJson(r, o.value(QStringLiteral("animals")), at(path, QStringLiteral("animals")), ids);
    if (o.contains(QStringLiteral("pins"))) res->pins = pinsFromJson(r, o.value(QStringLiteral("pins")), at(path, QStringLiteral("pins")));
    if (o.contains(QStringLiteral("handleEdges")))
        res->handleEdges = handleEdgesFromJson(r, o.value(QStringLiteral("handleEdges")), at(path, QStringLiteral("handleEdges")));
    if (o.contains(QStringLiteral("report"))) {
        const QJsonObject report = r.object(o.value(QStringLiteral("report")), at(path, QStringLiteral("report")));
        res->reportJson = QJsonDocument(report).toJson(QJsonDocument::Compact).toStdString();
    }

    const QString mp = at(path, QStringLiteral("mesh"));
    const QJsonObject mesh = r.object(o.value(QStringLiteral("mesh")), mp);
    const int nv = r.integer(mesh.value(QStringLiteral("vertexCount")), at(mp, QStringLiteral("vertexCount")));
    const int nf = r.integer(mesh.value(QStringLiteral("faceCount")), at(mp, QStringLiteral("faceCount")));
    if (nv < 0) r.fail(at(mp, QStringLiteral("vertexCount")), tr("must not be negative"));
    if (nf < 0) r.fail(at(mp, QStringLiteral("faceCount")), tr("must not be negative"));
    const QByteArray vb = r.binary(mesh.value(QStringLiteral("vertices")), at(mp, QStringLiteral("vertices")),
                                   static_cast<qsizetype>(nv) * 3 * static_cast<qsizetype>(sizeof(double)));
    const QByteArray fb = r.binary(mesh.value(QStringLiteral("faces")), at(mp, QStringLiteral("faces")),
                                   static_cast<qsizetype>(nf) * 3 * static_cast<qsizetype>(sizeof(qint32)));
    res->mesh.vertices.resize(static_cast<std::size_t>(nv));
    const auto* vin = reinterpret_cast<const uchar*>(vb.constData());
    for (int i = 0; i < nv; ++i)
        for (int k = 0; k < 3; ++k, vin += sizeof(double)) {
            const double x = qFromLittleEndian<double>(vin);
            if (!std::isfinite(x)) r.fail(at(mp, QStringLiteral("vertices")), tr("vertex %1 is not finite").arg(i));
            res->mesh.vertices[static_cast<std::size_t>(i)][k] = x;
        }
    res->mesh.faces.resize(static_cast<std::size_t>(nf));
    const auto* fin = reinterpret_cast<const uchar*>(fb.constData());
    for (int f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k, fin += sizeof(qint32)) {
            const qint32 v = qFromLittleEndian<qint32>(fin);
            if (v < 0 || v >= nv)
                r.fail(at(mp, QStringLiteral("faces")), tr("face %1 refers to vertex %2 (the mesh has %3)").arg(f).arg(v).arg(nv));
            res->mesh.faces[static_cast<std::size_t>(f)][k] = v;
        }
    return res;
}

}  // namespace

QByteArray serializeProject(const ProjectContents& contents, const QString& projectPath, const RecoveryInfo* recovery) {
    const QString dir = projectPath.isEmpty() ? QString() : QFileInfo(projectPath).absolutePath();
    QJsonObject root;
    root.insert(QStringLiteral("format"), QString::fromLatin1(kProjectFormatName));
    root.insert(QStringLiteral("version"), kProjectFormatVersion);
    root.insert(QStringLiteral("generator"), QStringLiteral("Zoomorph %1").arg(QStringLiteral(ZM_VERSION)));
    QJsonArray shapes;
    for (const ProjectShape& s : contents.shapes) shapes.append(shapeToJson(s, dir));
    root.insert(QStringLiteral("shapes"), shapes);
    root.insert(QStringLiteral("base"), contents.baseId.isEmpty() ? QJsonValue() : QJsonValue(contents.baseId));
    root.insert(QStringLiteral("animal"), contents.animalId.isEmpty() ? QJsonValue() : QJsonValue(contents.animalId));
    QJsonObject weights;
    for (auto it = contents.weights.cbegin(); it != contents.weights.cend(); ++it) weights.insert(it.key(), it.value());
    QJsonObject design;
    design.insert(QStringLiteral("weights"), weights);
    const QJsonObject terms = termsToJson(contents);
    if (!terms.isEmpty()) design.insert(QStringLiteral("terms"), terms);
    design = runSettingsToJson(contents.run, design);
    QJsonArray more;  // only shapes the project still has (a closed shape drops out)
    for (const QString& id : contents.setup.moreAnimals)
        for (const ProjectShape& s : contents.shapes)
            if (s.id == id) {
                more.append(id);
                break;
            }
    if (!more.isEmpty()) design.insert(QStringLiteral("moreAnimals"), more);
    if (!contents.setup.pins.empty())
        design.insert(QStringLiteral("pins"), pinsToJson({contents.setup.pins.begin(), contents.setup.pins.end()}));
    root.insert(QStringLiteral("design"), design);
    if (contents.result) root.insert(QStringLiteral("result"), resultToJson(*contents.result));
    if (recovery) {
        QJsonObject rec;
        rec.insert(QStringLiteral("originalPath"), recovery->originalPath);
        rec.insert(QStringLiteral("savedAt"), recovery->savedAt.toString(Qt::ISODateWithMs));
        root.insert(QStringLiteral("x-recovery"), rec);
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

ProjectContents parseProject(const QByteArray& json, const QString& projectPath, const ShapeResolver& resolver,
                             RecoveryInfo* recovery, QStringList* warningsOut) {
    QStringList ignored;
    QStringList* warnings = warningsOut ? warningsOut : &ignored;
    const QString name = projectPath.isEmpty() ? tr("project") : projectPath;
    Reader r(name);
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError)
        r.fail({}, tr("not a Zoomorph project (invalid JSON at byte %1: %2)").arg(err.offset).arg(err.errorString()));
    if (!doc.isObject()) r.fail({}, tr("not a Zoomorph project (the JSON is not an object)"));
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kProjectFormatName))
        r.fail(QStringLiteral("format"), tr("not a Zoomorph project (expected \"%1\")").arg(QLatin1String(kProjectFormatName)));
    const int version = r.integer(root.value(QStringLiteral("version")), QStringLiteral("version"));
    if (version > kProjectFormatVersion)
        r.fail({}, tr("the project was written by a newer Zoomorph (project format version %1; this version reads "
                      "up to %2). Update Zoomorph to open it.")
                       .arg(version)
                       .arg(kProjectFormatVersion));
    if (version < 1) r.fail(QStringLiteral("version"), tr("unknown project format version %1").arg(version));

    const QString dir = projectPath.isEmpty() ? QString() : QFileInfo(projectPath).absolutePath();
    ProjectContents c;
    const QJsonArray shapes = r.array(root.value(QStringLiteral("shapes")), QStringLiteral("shapes"));
    QSet<QString> ids;
    for (qsizetype i = 0; i < shapes.size(); ++i) {
        const QString path = at(QStringLiteral("shapes"), i);
        ProjectShape p = shapeFromJson(r, r.object(shapes.at(i), path), path, dir, resolver, *warnings);
        if (ids.contains(p.id)) r.fail(at(path, QStringLiteral("id")), tr("id \"%1\" appears twice").arg(p.id));
        ids.insert(p.id);
        c.shapes.push_back(std::move(p));
    }
    auto selection = [&](const char* key) -> QString {
        const QJsonValue v = root.value(QLatin1String(key));
        if (v.isNull() || v.isUndefined()) return {};
        const QString id = r.string(v, QLatin1String(key));
        if (!ids.contains(id)) r.fail(QLatin1String(key), tr("refers to shape \"%1\", which the project does not have").arg(id));
        return id;
    };
    c.baseId = selection("base");
    c.animalId = selection("animal");
    if (root.contains(QStringLiteral("design"))) {
        const QJsonObject design = r.object(root.value(QStringLiteral("design")), QStringLiteral("design"));
        termSettingsFromJson(r, design, c, *warnings);
        runSettingsFromJson(r, design, c.run, *warnings);
        if (design.contains(QStringLiteral("moreAnimals"))) {
            const QJsonArray more = r.array(design.value(QStringLiteral("moreAnimals")), QStringLiteral("design.moreAnimals"));
            for (qsizetype i = 0; i < more.size(); ++i) {
                const QString mp = at(QStringLiteral("design.moreAnimals"), i);
                const QString id = r.string(more.at(i), mp);
                if (!ids.contains(id)) r.fail(mp, tr("refers to shape \"%1\", which the project does not have").arg(id));
                c.setup.moreAnimals << id;
            }
        }
        if (design.contains(QStringLiteral("pins")))
            for (const auto& [h, p] : pinsFromJson(r, design.value(QStringLiteral("pins")), QStringLiteral("design.pins")))
                c.setup.pins[h] = p;
    }
    if (root.contains(QStringLiteral("result")) && !root.value(QStringLiteral("result")).isNull())
        c.result = resultFromJson(r, r.object(root.value(QStringLiteral("result")), QStringLiteral("result")),
                                  QStringLiteral("result"), ids);
    if (recovery && root.contains(QStringLiteral("x-recovery"))) {
        const QJsonObject rec = root.value(QStringLiteral("x-recovery")).toObject();
        recovery->originalPath = rec.value(QStringLiteral("originalPath")).toString();
        recovery->savedAt = QDateTime::fromString(rec.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
    }
    return c;
}

void saveProject(const ProjectContents& contents, const QString& path) {
    const QByteArray bytes = serializeProject(contents, path);
    writeFileAtomically(QFile::encodeName(path).toStdString(),
                        [&](std::ostream& out) { out.write(bytes.constData(), bytes.size()); });
}

ProjectContents loadProject(const QString& path, const ShapeResolver& resolver, RecoveryInfo* recovery,
                            QStringList* warnings) {
    QFile f(path);
    if (!f.exists()) throw IoError(path.toStdString(), tr("no such file").toStdString());
    if (!f.open(QIODevice::ReadOnly)) throw IoError(path.toStdString(), f.errorString().toStdString());
    const QByteArray bytes = f.readAll();
    return parseProject(bytes, QFileInfo(path).absoluteFilePath(), resolver, recovery, warnings);
}

}  // namespace zm::doc
