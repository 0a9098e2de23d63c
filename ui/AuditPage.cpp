#include "ui/AuditPage.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include "ui/AppContext.h"
#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {
enum Column { kWhenColumn, kWhoColumn, kWhatColumn, kFieldColumn, kOldColumn, kNewColumn };
constexpr int kColumnCount = 6;
}  // namespace

AuditPage::AuditPage(AppContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    buildUi();
    retranslateUi();
    connect(&m_context, &AppContext::userChanged, this, &AuditPage::reload);
    reload();
}

void AuditPage::buildUi() {
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    m_filterLabel = new QLabel(this);
    m_filter = new QLineEdit(this);
    m_filter->setObjectName(QStringLiteral("auditFilter"));
    m_filter->setClearButtonEnabled(true);
    m_filterLabel->setBuddy(m_filter);
    m_refresh = new QPushButton(this);
    m_refresh->setObjectName(QStringLiteral("auditRefresh"));
    top->addWidget(m_filterLabel);
    top->addWidget(m_filter, 1);
    top->addWidget(m_refresh);
    layout->addLayout(top);
    m_notice = new QLabel(this);
    m_notice->setObjectName(QStringLiteral("auditNotice"));
    m_notice->setWordWrap(true);
    m_notice->hide();
    layout->addWidget(m_notice);

    m_model = new QStandardItemModel(0, kColumnCount, this);
    m_proxy = new QSortFilterProxyModel(this);
    m_proxy->setSourceModel(m_model);
    m_proxy->setFilterKeyColumn(-1);  // any column
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_view = new QTableView(this);
    m_view->setObjectName(QStringLiteral("auditTable"));
    m_view->setModel(m_proxy);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setAlternatingRowColors(true);
    m_view->verticalHeader()->setVisible(false);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->setWordWrap(false);
    m_view->setTabKeyNavigation(false);
    layout->addWidget(m_view, 1);

    setTabOrder(m_filter, m_refresh);
    setTabOrder(m_refresh, m_view);
    connect(m_filter, &QLineEdit::textChanged, m_proxy,
            &QSortFilterProxyModel::setFilterFixedString);
    connect(m_refresh, &QPushButton::clicked, this, &AuditPage::reload);
}

void AuditPage::retranslateUi() {
    m_filterLabel->setText(tr("&Filter:"));
    m_filter->setPlaceholderText(tr("Any text: a login, a field, a value…"));
    m_filter->setAccessibleName(tr("Filter the audit log"));
    m_refresh->setText(tr("&Refresh"));
    m_refresh->setAccessibleName(tr("Refresh the audit log"));
    m_model->setHorizontalHeaderLabels(
        {tr("When"), tr("Who"), tr("What"), tr("Field"), tr("Old value"), tr("New value")});
    m_view->setAccessibleName(tr("Audit log"));
}

void AuditPage::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        reload();  // entity names and the notice
    }
}

void AuditPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    reload();
}

QString AuditPage::entityLabel(const QString& entity) const {
    if (entity == QLatin1String("patient")) return tr("patient");
    if (entity == QLatin1String("prescription")) return tr("prescription");
    if (entity == QLatin1String("gains")) return tr("gains");
    if (entity == QLatin1String("calibration")) return tr("calibration");
    if (entity == QLatin1String("user")) return tr("user");
    if (entity == QLatin1String("preset")) return tr("preset");
    if (entity == QLatin1String("plan")) return tr("therapy plan");
    if (entity == QLatin1String("plan_step")) return tr("plan step");
    if (entity == QLatin1String("login")) return tr("sign-in");
    if (entity == QLatin1String("gain_set")) return tr("gain set");
    if (entity == QLatin1String("identified_model")) return tr("identified model");
    return entity;
}

void AuditPage::reload() {
    m_model->removeRows(0, m_model->rowCount());
    QString notice;
    std::vector<AuditEntry> entries;
    if (!m_context.records()) {
        notice = tr("No records database is open.");
    } else if (!m_context.user()) {
        notice = tr("Log in to read the audit log.");
    } else {
        try {
            entries = m_context.records()->auditLog(*m_context.user(), kMaxEntries);
        } catch (const RecordsError& error) {
            notice = error.message();
        }
    }
    const QLocale locale;
    for (const AuditEntry& entry : entries) {
        QList<QStandardItem*> row;
        auto* when =
            new QStandardItem(locale.toString(entry.at.toLocalTime(), QLocale::ShortFormat));
        when->setData(entry.id, Qt::UserRole);
        when->setToolTip(entry.at.toString(Qt::ISODate));
        row << when << new QStandardItem(entry.login)
            << new QStandardItem(
                   entry.entityId != 0
                       ? tr("%1 #%2").arg(entityLabel(entry.entity)).arg(entry.entityId)
                       : entityLabel(entry.entity))
            << new QStandardItem(entry.field) << new QStandardItem(entry.oldValue)
            << new QStandardItem(entry.newValue);
        m_model->appendRow(row);
    }
    if (!notice.isEmpty()) {
        m_notice->setText(notice);
    }
    m_notice->setVisible(!notice.isEmpty());
    m_view->resizeColumnsToContents();
    m_view->horizontalHeader()->setStretchLastSection(true);
}

int AuditPage::entryCount() const { return m_model->rowCount(); }

int AuditPage::visibleRowCount() const { return m_proxy->rowCount(); }

QString AuditPage::visibleText(int row, int column) const {
    return m_proxy->index(row, column).data().toString();
}

QString AuditPage::notice() const { return m_notice->isHidden() ? QString() : m_notice->text(); }

void AuditPage::setFilterText(const QString& text) { m_filter->setText(text); }

}  // namespace softcpm
