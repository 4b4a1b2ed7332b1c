// SPDX-License-Identifier: GPL-3.0-or-later
// ModelDocument: the model file that the editor shows. It knows the file's path, whether the
// editor's text has unsaved changes, and what the file held when it was last read or written,
// so that Save never writes over a newer file unseen. Every path that replaces the editor's
// text asks it first (Save, Discard or Cancel). Saving goes through QSaveFile.
#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QFileSystemWatcher>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <functional>

class QPlainTextEdit;
class QWidget;

namespace gaitsym::gui {

// The file-name questions of the window (QFileDialog's by default). Tests replace them with
// answers of their own; the questions about unsaved text stay real dialogs.
struct FileNamePrompts {
    using Single = std::function<QString(QWidget *parent, const QString &caption,
                                         const QString &folder, const QString &filter)>;
    using Multiple = std::function<QStringList(QWidget *parent, const QString &caption,
                                               const QString &folder, const QString &filter)>;
    Single openFileName;
    Multiple openFileNames;
    Single saveFileName;
    // An existing folder (the filter is not used).
    Single existingFolder;
};
FileNamePrompts &fileNamePrompts();

class ModelDocument : public QObject {
    Q_OBJECT
public:
    ModelDocument(QPlainTextEdit *editor, QWidget *dialogParent);

    const QString &path() const { return m_path; }
    bool isModified() const;
    // The file's text into the editor, which then has no unsaved changes; the file is watched.
    // False (and the editor untouched) when it cannot be read.
    bool load(const QString &path);
    // Before the editor's text is replaced (`action` says by what, "Open other.xml"): with
    // unsaved changes, asks Save, Discard or Cancel. True when the caller may go on.
    bool maybeReplace(const QString &action);
    // Writes the editor's text to the file. When the file has changed since it was read or
    // written, asks first whether to overwrite it.
    bool save();
    // Asks for a file name (starting beside the current file) and writes the text there; the
    // document is that file from then on.
    bool saveAs();
    // The file's bytes differ from what was last read or written.
    bool changedOnDisk() const;
    // A file in a temporary folder (New from Geometry's): Save asks where to put it, as Save
    // As does. Loading another file, or saving elsewhere, ends it.
    void setTemporary(bool temporary) { m_temporary = temporary; }
    bool isTemporary() const { return m_temporary; }

signals:
    void pathChanged(const QString &path);
    // Another program changed the watched file.
    void fileChanged(const QString &path);
    void saved(const QString &path);

private:
    bool write(const QString &path);
    void watch(const QString &path);
    // On the watcher's report, or when the once-a-second look finds the file's time or size
    // changed (a watcher can miss a change): tells when the bytes differ from the editor's.
    void checkDisk();
    struct Stamp {
        QDateTime modified;
        qint64 size = -1;
        bool operator==(const Stamp &) const = default;
    };
    Stamp stampNow() const;

    QPlainTextEdit *m_editor;
    QWidget *m_parent;
    QString m_path;
    QByteArray m_diskBytes; // the file as last read or written
    QFileSystemWatcher m_watcher;
    QTimer m_poll;
    Stamp m_seen; // the file's time and size when last read, written or reported
    bool m_temporary = false;
};

} // namespace gaitsym::gui
