// SPDX-License-Identifier: GPL-3.0-or-later
// ModelDocument: the editor's file, its unsaved changes, and the questions before losing them.
#include "ModelDocument.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSaveFile>

namespace gaitsym::gui {

namespace {
constexpr qint64 kMaxText = 64 << 20; // as the loader's limit

bool readAll(const QString &path, QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    bytes = f.read(kMaxText);
    return true;
}
} // namespace

FileNamePrompts &fileNamePrompts()
{
    static FileNamePrompts prompts{
        [](QWidget *parent, const QString &caption, const QString &folder, const QString &filter) {
            return QFileDialog::getOpenFileName(parent, caption, folder, filter);
        },
        [](QWidget *parent, const QString &caption, const QString &folder, const QString &filter) {
            return QFileDialog::getOpenFileNames(parent, caption, folder, filter);
        },
        [](QWidget *parent, const QString &caption, const QString &folder, const QString &filter) {
            return QFileDialog::getSaveFileName(parent, caption, folder, filter);
        },
        [](QWidget *parent, const QString &caption, const QString &folder, const QString &) {
            return QFileDialog::getExistingDirectory(parent, caption, folder);
        }};
    return prompts;
}

ModelDocument::ModelDocument(QPlainTextEdit *editor, QWidget *dialogParent)
    : QObject(dialogParent), m_editor(editor), m_parent(dialogParent)
{
    connect(&m_watcher, &QFileSystemWatcher::fileChanged, this, [this](const QString &path) {
        // Editors that replace the file take it off the watch list: watch it again.
        if (!m_watcher.files().contains(path) && QFileInfo::exists(path))
            m_watcher.addPath(path);
        if (path == m_path)
            checkDisk();
    });
    m_poll.setInterval(1000);
    connect(&m_poll, &QTimer::timeout, this, [this] {
        if (!m_path.isEmpty() && stampNow() != m_seen)
            checkDisk();
    });
    m_poll.start();
}

ModelDocument::Stamp ModelDocument::stampNow() const
{
    const QFileInfo info(m_path);
    return info.exists() ? Stamp{info.lastModified(), info.size()} : Stamp{};
}

void ModelDocument::checkDisk()
{
    m_seen = stampNow();
    if (changedOnDisk())
        emit fileChanged(m_path);
}

bool ModelDocument::isModified() const
{
    return m_editor->document()->isModified();
}

void ModelDocument::watch(const QString &path)
{
    if (!m_watcher.files().isEmpty())
        m_watcher.removePaths(m_watcher.files());
    if (!path.isEmpty())
        m_watcher.addPath(path);
}

bool ModelDocument::load(const QString &path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QByteArray bytes;
    if (!readAll(absolute, bytes))
        return false;
    m_diskBytes = bytes;
    m_editor->setPlainText(QString::fromUtf8(bytes));
    m_editor->document()->setModified(false);
    const bool moved = absolute != m_path;
    m_path = absolute;
    m_temporary = false;
    watch(m_path);
    m_seen = stampNow();
    if (moved)
        emit pathChanged(m_path);
    return true;
}

bool ModelDocument::changedOnDisk() const
{
    if (m_path.isEmpty())
        return false;
    QByteArray bytes;
    if (!readAll(m_path, bytes))
        return QFileInfo::exists(m_path) || !m_diskBytes.isEmpty();
    return bytes != m_diskBytes;
}

bool ModelDocument::maybeReplace(const QString &action)
{
    if (!isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, "Unsaved changes",
                    QString("The editor's text of %1 has changes that are not saved.")
                        .arg(QFileInfo(m_path).fileName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_parent);
    box.setInformativeText(action + " would replace them. Save them first?");
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool ModelDocument::save()
{
    if (m_path.isEmpty() || m_temporary)
        return saveAs();
    if (changedOnDisk()) {
        const auto answer = QMessageBox::warning(
            m_parent, "Save",
            QString("%1 has changed on disk since the editor read it. Overwrite it with the "
                    "editor's text?")
                .arg(QFileInfo(m_path).fileName()),
            QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Save)
            return false;
    }
    return write(m_path);
}

bool ModelDocument::saveAs()
{
    // A temporary file's name is suggested in the home folder rather than in its own.
    const QString suggested = m_path.isEmpty() ? QString("model.xml")
                              : m_temporary    ? QDir::home().filePath(QFileInfo(m_path).fileName())
                                               : m_path;
    const QString path = fileNamePrompts().saveFileName(m_parent, "Save the model as", suggested,
                                                        "GaitSym models (*.xml);;All (*)");
    if (path.isEmpty())
        return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (!write(absolute))
        return false;
    m_temporary = false;
    if (absolute != m_path) {
        m_path = absolute;
        watch(m_path);
        m_seen = stampNow();
        emit pathChanged(m_path);
    }
    return true;
}

bool ModelDocument::write(const QString &path)
{
    const QByteArray bytes = m_editor->toPlainText().toUtf8();
    QSaveFile out(path);
    const bool ok =
        out.open(QIODevice::WriteOnly) && out.write(bytes) == bytes.size() && out.commit();
    if (!ok) {
        QMessageBox::warning(m_parent, "Save", "Cannot write " + path + ": " + out.errorString());
        return false;
    }
    m_diskBytes = bytes;
    // QSaveFile replaces the file, so the watcher lost it.
    if (path == m_path) {
        watch(m_path);
        m_seen = stampNow();
    }
    m_editor->document()->setModified(false);
    emit saved(path);
    return true;
}

} // namespace gaitsym::gui
