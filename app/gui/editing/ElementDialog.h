// SPDX-License-Identifier: GPL-3.0-or-later
// ElementDialog: the dialog that creates or edits one element of the model text. Its fields
// come from the element's attribute description (config/AttributeSchema.h), so a described
// attribute has a field without widget code of its own. What it shows as problems is what the
// parser says of the element in the text that OK would make, and OK refuses while the parser
// finds an error there.
#pragma once

#include "ModelTextEdits.h"
#include "scene/Scene.h"

#include <QDialog>
#include <QStringList>

#include <Eigen/Geometry>

#include <memory>
#include <optional>

class QLineEdit;

namespace gaitsym::gui {

struct ElementDialogSetup {
    QString modelText;     // the editor's text now
    QString fileName;      // the model's file, for the parser's messages and relative files
    QString graphicsRoot;  // searched first for meshes
    int elementIndex = -1; // the element edited, in the parse of modelText; -1: a new one
    QString elementName;   // a new element's kind ("JOINT")
    QString type, strap;   // a new element's Type and Strap (empty: the first)
    // The 3D cursor ("use cursor"): where it is now, the body it was put on and that body's
    // pose now, so that a point on a moved body is taken where it is on the model's start.
    std::optional<Eigen::Vector3d> cursor;
    QString cursorBody;
    std::optional<scene::Pose> cursorBodyPose;
};

class ElementDialog : public QDialog {
    Q_OBJECT
public:
    explicit ElementDialog(ElementDialogSetup setup, QWidget *parent = nullptr);
    ~ElementDialog() override;

    QString elementName() const;
    QString elementId() const;
    // The element's attributes as OK writes them, in order.
    AttributeList attributes() const;
    // The edits of the model text that OK makes: one insertion for a new element; for an
    // existing one, each changed value replaced, each emptied attribute removed and each new
    // one added, everything else left as it was.
    QList<TextEdit> edits() const;
    // "Create JOINT Knee" or "Edit JOINT Knee": the undo step's name.
    QString actionName() const;
    // What the parser says now of the element (errors, warnings, notes), as listed.
    QStringList problems() const;
    bool hasErrors() const;
    // The field of an attribute (its object name is the attribute's name), for tests.
    QWidget *field(const QString &attribute) const;

public slots:
    // Refused, with the reasons listed, while the parser finds an error in the element.
    void accept() override;

private:
    void buildForm();
    // Parses the text OK would make and lists what the parser says of the element.
    void check();
    // The 3D cursor into a point field, or (direction) the direction from the element's first
    // point to it into an axis field: in world coordinates, or in the element's body's frame.
    void useCursor(QLineEdit *line, const QString &attribute, bool bodyFrame, bool direction);
    // Asks for a marker (an axis: two, the direction from the first to the second) and the
    // coordinates, and puts its point at the model's start into the field, converted as
    // useCursor converts the cursor's.
    void useMarkers(QLineEdit *line, const QString &attribute, bool direction);
    // The body whose frame a field's value is in: its element's body for it, else `fallback`.
    QString frameBodyOf(const QString &attribute, const QString &fallback) const;
    // A point (or a direction) in world coordinates as the field writes it: in world
    // coordinates, or in the frame of its body (`fallback` when the element names none), with
    // plain numbers where OldStyleInputs reads them so; empty when it cannot be written.
    QString valueText(const QString &attribute, const Eigen::Vector3d &value, bool bodyFrame,
                      bool direction, const QString &fallback, int digits) const;
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace gaitsym::gui
