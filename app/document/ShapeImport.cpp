#include "document/ShapeImport.h"

#include "catalog/Manifest.h"
#include "io/MeshIO.h"
#include "shape/ShapeIO.h"

#include <QCoreApplication>
#include <QFile>
#include <QDir>
#include <QFileInfo>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::ShapeImport", text); }

/// Role, category and up from a manifest.csv beside the mesh, when it lists the mesh.
void applyManifest(const QString& meshPath, zm::Shape& shape, ImportResult& r) {
    QStringList& warnings = r.warnings;
    const QFileInfo info(meshPath);
    const QString manifest = info.dir().filePath(QStringLiteral("manifest.csv"));
    if (!QFileInfo::exists(manifest)) return;
    try {
        const Manifest m = readManifest(QFile::encodeName(manifest).toStdString());
        auto it = m.find(info.completeBaseName().toStdString());
        if (it == m.end()) return;
        shape.annotations.role = it->second.role;
        shape.annotations.category = it->second.category;
        if (it->second.up) shape.annotations.up = *it->second.up, r.knownUp = *it->second.up;
        warnings << tr("role %1 and category \"%2\" from %3")
                        .arg(QString::fromStdString(toString(it->second.role)), QString::fromStdString(it->second.category), manifest);
    } catch (const std::exception& e) {
        warnings << tr("%1 was not used: %2").arg(manifest, QString::fromUtf8(e.what()));
    }
}
}  // namespace

ImportResult importShapeFile(const QString& path) {
    ImportResult r;
    r.path = QFileInfo(path).absoluteFilePath();
    try {
        LoadedShape loaded = loadShape(QFile::encodeName(r.path).toStdString());
        for (const std::string& w : loaded.warnings) r.warnings << QString::fromStdString(w);
        if (loaded.import.polygonsTriangulated > 0)
            r.warnings << tr("%1 polygons were triangulated").arg(loaded.import.polygonsTriangulated);
        r.shape = std::move(loaded.shape);
        if (r.shape.name.empty()) r.shape.name = QFileInfo(path).completeBaseName().toStdString();
        if (r.shape.annotations.name.empty()) r.shape.annotations.name = r.shape.name;
        r.needsAnnotation = loaded.annotationsPath.empty();
        r.hadSegmentation = r.shape.segmented();
        if (r.needsAnnotation) applyManifest(r.path, r.shape, r);
        if (!r.shape.segmented()) {
            r.shape.faceSegments.assign(static_cast<std::size_t>(r.shape.mesh.faceCount()), 0);
            r.shape.annotations.segments[0].name = "whole";
            r.warnings << tr("no segmentation found: all faces are in one segment \"whole\" (paint faces to split it)");
        }
        r.ok = true;
    } catch (const std::exception& e) {
        r.error = QString::fromUtf8(e.what());
    } catch (...) {
        r.error = tr("%1: unknown error").arg(path);
    }
    return r;
}

QString meshFileFilter() {
    QStringList patterns;
    for (const std::string& ext : supportedImportExtensions()) patterns << QStringLiteral("*.") + QString::fromStdString(ext);
    return tr("Meshes (%1)").arg(patterns.join(QLatin1Char(' '))) + QStringLiteral(";;") + tr("All files (*)");
}

}  // namespace zm::doc
