#pragma once
/// @file AuditPage.h
/// The audit log: when, who, what (entity and id), field, old and new value, newest first,
/// with a filter box that keeps the rows containing its text in any column. What a user may
/// read is decided by RecordStore::auditLog() (a therapist sees patient records only).

#include <QString>
#include <QWidget>

class QEvent;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QStandardItemModel;
class QTableView;

namespace softcpm {

class AppContext;

/// GUI thread only.
class AuditPage final : public QWidget {
    Q_OBJECT

public:
    static constexpr int kMaxEntries = 5000;

    explicit AuditPage(AppContext& context, QWidget* parent = nullptr);

    /// Re-reads the log of the logged-in user.
    void reload();
    /// Entries read, and rows shown through the filter.
    int entryCount() const;
    int visibleRowCount() const;
    /// The text of @p column (0 when .. 5 new value) of the visible @p row.
    QString visibleText(int row, int column) const;
    /// The notice above the table (why nothing is shown), empty when entries are shown.
    QString notice() const;
    void setFilterText(const QString& text);

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    QString entityLabel(const QString& entity) const;

    AppContext& m_context;
    QLabel* m_filterLabel = nullptr;
    QLineEdit* m_filter = nullptr;
    QPushButton* m_refresh = nullptr;
    QLabel* m_notice = nullptr;
    QStandardItemModel* m_model = nullptr;
    QSortFilterProxyModel* m_proxy = nullptr;
    QTableView* m_view = nullptr;
};

}  // namespace softcpm
