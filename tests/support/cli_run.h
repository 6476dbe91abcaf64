#pragma once

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

/// @file
/// armtune-cli run as a process, for the command-line tests: the target defines
/// ARMTUNE_CLI_PATH, the program's path.

namespace armtune::test {

struct Run {
    int exitCode = -1; ///< -1: it did not finish within a minute; -2: it crashed
    QByteArray out, err;
};

/// Runs `program` with `args`, and `input` on its standard input when given.
inline Run runProgram(const QString& program, const QStringList& args,
                      const QByteArray* input = nullptr) {
    QProcess p;
    p.start(program, args);
    if (input) {
        p.write(*input);
        p.closeWriteChannel();
    }
    Run r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// Runs armtune-cli with `args`, and `input` on its standard input when given.
inline Run runCli(const QStringList& args, const QByteArray* input = nullptr) {
    return runProgram(QStringLiteral(ARMTUNE_CLI_PATH), args, input);
}

inline QJsonObject json(const QByteArray& text) { return QJsonDocument::fromJson(text).object(); }

/// A CSV without its "# " comment lines (the inputs that simulate writes before the series).
inline QByteArray csvData(const QByteArray& text) {
    QByteArray out;
    for (const QByteArray& line : text.split('\n')) {
        if (!line.startsWith('#') && !line.isEmpty()) {
            out += line + '\n';
        }
    }
    return out;
}

} // namespace armtune::test
