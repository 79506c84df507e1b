#pragma once
// Small file helpers the studio tests share: write bytes to a file (a damaged project, a
// hand-edited one) and read the "design" object of a saved project file.
#include <QByteArray>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QtTest>

namespace zmtest {

inline void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

/// The project file's "design" object; empty when the file cannot be read.
inline QJsonObject readDesign(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("design")).toObject();
}

}  // namespace zmtest
