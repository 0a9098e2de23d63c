#include "ui/records/SessionHdf5Export.h"

#include <hdf5.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <array>
#include <memory>

#include "ui/records/RecordStore.h"
#include "ui/records/SessionArchive.h"
#include "ui/records/SessionExport.h"

namespace softcpm {

namespace {

constexpr hsize_t kChunk = 65536;  ///< samples per chunk and per write

/// Closes an HDF5 handle with its close function when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : m_id(id), m_close(close) {}
    ~Handle() {
        if (m_id >= 0) m_close(m_id);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return m_id; }
    bool valid() const { return m_id >= 0; }

private:
    hid_t m_id;
    herr_t (*m_close)(hid_t);
};

class Writer {
public:
    explicit Writer(const QString& path) : m_path(path) {}

    [[noreturn]] void fail(const QString& what) const {
        throw RecordsError(QStringLiteral("%1: cannot be written (HDF5: %2)").arg(m_path, what));
    }
    void check(herr_t status, const char* what) const {
        if (status < 0) fail(QString::fromLatin1(what));
    }
    hid_t checked(hid_t id, const char* what) const {
        if (id < 0) fail(QString::fromLatin1(what));
        return id;
    }

    void stringAttribute(hid_t where, const QString& name, const QString& value) const {
        const QByteArray bytes = value.toUtf8();
        Handle type(checked(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
        check(H5Tset_size(type, static_cast<size_t>(std::max<qsizetype>(bytes.size(), 1))),
              "string size");
        check(H5Tset_cset(type, H5T_CSET_UTF8), "string charset");
        Handle space(checked(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
        Handle attr(checked(H5Acreate2(where, name.toUtf8().constData(), type, space, H5P_DEFAULT,
                                       H5P_DEFAULT),
                            "attribute"),
                    H5Aclose);
        const QByteArray padded = bytes.isEmpty() ? QByteArray(1, '\0') : bytes;
        check(H5Awrite(attr, type, padded.constData()), "attribute write");
    }
    void numberAttribute(hid_t where, const QString& name, double value) const {
        Handle space(checked(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
        Handle attr(checked(H5Acreate2(where, name.toUtf8().constData(), H5T_IEEE_F64LE, space,
                                       H5P_DEFAULT, H5P_DEFAULT),
                            "attribute"),
                    H5Aclose);
        check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "attribute write");
    }

    /// A JSON object as attributes of @p where; nested objects become groups of that name,
    /// arrays their JSON text, booleans 0/1 numbers, null the string "null".
    void jsonAttributes(hid_t where, const QJsonObject& object) const {
        for (auto it = object.begin(); it != object.end(); ++it) {
            const QJsonValue v = it.value();
            if (v.isObject()) {
                Handle group(checked(H5Gcreate2(where, it.key().toUtf8().constData(), H5P_DEFAULT,
                                                H5P_DEFAULT, H5P_DEFAULT),
                                     "group"),
                             H5Gclose);
                jsonAttributes(group, v.toObject());
            } else if (v.isDouble()) {
                numberAttribute(where, it.key(), v.toDouble());
            } else if (v.isBool()) {
                numberAttribute(where, it.key(), v.toBool() ? 1.0 : 0.0);
            } else if (v.isString()) {
                stringAttribute(where, it.key(), v.toString());
            } else if (v.isArray()) {
                stringAttribute(
                    where, it.key(),
                    QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact)));
            } else {
                stringAttribute(where, it.key(), QStringLiteral("null"));
            }
        }
    }

private:
    QString m_path;
};

hid_t fileTypeOf(const SampleChannel& c) {
    switch (c.type) {
        case SampleValueType::Sequence:
            return H5T_STD_U64LE;
        case SampleValueType::State:
            return H5T_STD_U8LE;
        case SampleValueType::Flags:
            return H5T_STD_U32LE;
        case SampleValueType::Time:
        case SampleValueType::Real:
            break;
    }
    return H5T_IEEE_F64LE;
}

/// One extendible, chunked dataset per channel, filled a chunk at a time.
class ChannelDatasets {
public:
    ChannelDatasets(const Writer& w, hid_t group) : m_writer(w) {
        const hsize_t zero = 0;
        const hsize_t unlimited = H5S_UNLIMITED;
        Handle space(w.checked(H5Screate_simple(1, &zero, &unlimited), "dataspace"), H5Sclose);
        Handle properties(w.checked(H5Pcreate(H5P_DATASET_CREATE), "properties"), H5Pclose);
        w.check(H5Pset_chunk(properties, 1, &kChunk), "chunking");
        for (const SampleChannel& c : sampleChannels()) {
            const QByteArray name(c.name.data(), static_cast<qsizetype>(c.name.size()));
            const hid_t set = w.checked(H5Dcreate2(group, name.constData(), fileTypeOf(c), space,
                                                   H5P_DEFAULT, properties, H5P_DEFAULT),
                                        "dataset");
            m_sets.push_back(std::make_unique<Handle>(set, H5Dclose));
            w.stringAttribute(
                set, QStringLiteral("unit"),
                QString::fromLatin1(c.unit.data(), static_cast<qsizetype>(c.unit.size())));
            w.numberAttribute(set, QStringLiteral("resolution"), c.resolution);
            w.stringAttribute(set, QStringLiteral("csv_column"),
                              QString::fromLatin1(c.csvColumn.data(),
                                                  static_cast<qsizetype>(c.csvColumn.size())));
            if (c.type == SampleValueType::State) {
                w.stringAttribute(set, QStringLiteral("states"),
                                  sessionStateTexts().join(QLatin1Char(',')));
            }
            if (c.type == SampleValueType::Flags) {
                QStringList bits;
                for (const SampleFlagBit& f : kSampleFlagBits) {
                    bits << QStringLiteral("%1=%2")
                                .arg(QString::fromLatin1(f.name.data(),
                                                         static_cast<qsizetype>(f.name.size())))
                                .arg(f.bit);
                }
                w.stringAttribute(set, QStringLiteral("bits"), bits.join(QLatin1Char(',')));
            }
        }
        m_buffer.resize(sampleChannels().size() * kChunk);
    }

    void add(const RecordedSample& s) {
        const std::span<const SampleChannel> channels = sampleChannels();
        for (std::size_t c = 0; c < channels.size(); ++c) {
            m_buffer[c * kChunk + m_filled] = channels[c].get(s);
        }
        if (++m_filled == kChunk) flush();
    }

    void flush() {
        if (m_filled == 0) return;
        const hsize_t newSize = m_written + m_filled;
        const hsize_t count = m_filled;
        Handle memory(m_writer.checked(H5Screate_simple(1, &count, nullptr), "memory space"),
                      H5Sclose);
        for (std::size_t c = 0; c < m_sets.size(); ++c) {
            const hid_t set = *m_sets[c];
            m_writer.check(H5Dset_extent(set, &newSize), "extend");
            Handle file(m_writer.checked(H5Dget_space(set), "file space"), H5Sclose);
            m_writer.check(
                H5Sselect_hyperslab(file, H5S_SELECT_SET, &m_written, nullptr, &count, nullptr),
                "select");
            // Doubles in memory; HDF5 converts to the channel's file type (whole numbers exact).
            m_writer.check(H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, file, H5P_DEFAULT,
                                    m_buffer.data() + c * kChunk),
                           "write");
        }
        m_written = newSize;
        m_filled = 0;
    }

    hsize_t written() const { return m_written; }

private:
    const Writer& m_writer;
    std::vector<std::unique_ptr<Handle>> m_sets;
    std::vector<double> m_buffer;  // channel-major, kChunk per channel
    hsize_t m_filled = 0;
    hsize_t m_written = 0;
};

struct EventRow {
    double timeS;
    const char* kind;
    const char* cause;
    const char* fromState;
    const char* toState;
    double value;
    double limit;
    int channel;
    const char* detail;
};

void writeEvents(const Writer& w, hid_t file, const std::vector<RecordedEvent>& events) {
    Handle text(w.checked(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    w.check(H5Tset_size(text, H5T_VARIABLE), "string size");
    w.check(H5Tset_cset(text, H5T_CSET_UTF8), "string charset");
    Handle row(w.checked(H5Tcreate(H5T_COMPOUND, sizeof(EventRow)), "compound"), H5Tclose);
    w.check(H5Tinsert(row, "time_s", HOFFSET(EventRow, timeS), H5T_NATIVE_DOUBLE), "field");
    w.check(H5Tinsert(row, "kind", HOFFSET(EventRow, kind), text), "field");
    w.check(H5Tinsert(row, "cause", HOFFSET(EventRow, cause), text), "field");
    w.check(H5Tinsert(row, "from_state", HOFFSET(EventRow, fromState), text), "field");
    w.check(H5Tinsert(row, "to_state", HOFFSET(EventRow, toState), text), "field");
    w.check(H5Tinsert(row, "value", HOFFSET(EventRow, value), H5T_NATIVE_DOUBLE), "field");
    w.check(H5Tinsert(row, "limit", HOFFSET(EventRow, limit), H5T_NATIVE_DOUBLE), "field");
    w.check(H5Tinsert(row, "channel", HOFFSET(EventRow, channel), H5T_NATIVE_INT), "field");
    w.check(H5Tinsert(row, "detail", HOFFSET(EventRow, detail), text), "field");
    std::vector<std::array<QByteArray, 5>> texts;
    texts.reserve(events.size());
    std::vector<EventRow> rows;
    rows.reserve(events.size());
    for (const RecordedEvent& e : events) {
        texts.push_back({e.kind.toUtf8(), e.cause.toUtf8(), e.fromState.toUtf8(),
                         e.toState.toUtf8(), e.detail.toUtf8()});
        const auto& t = texts.back();
        rows.push_back({e.timeS, t[0].constData(), t[1].constData(), t[2].constData(),
                        t[3].constData(), e.value, e.limit, e.channel, t[4].constData()});
    }
    const hsize_t count = rows.size();
    Handle space(w.checked(H5Screate_simple(1, &count, nullptr), "dataspace"), H5Sclose);
    Handle set(
        w.checked(H5Dcreate2(file, "events", row, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  "events dataset"),
        H5Dclose);
    if (!rows.empty())
        w.check(H5Dwrite(set, row, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()), "events");
}

}  // namespace

std::vector<DamagedSampleBlock> exportSessionHdf5(
    Database& db, qint64 sessionId, const QString& path,
    const std::function<void(qint64 done, qint64 total)>& progress) {
    requireSamplesInDatabase(db, sessionId);  // archived: refused before anything is written
    const QJsonObject summary = sessionSummaryJson(db, sessionId);  // throws if not there
    const qint64 total = static_cast<qint64>(summary.value(QStringLiteral("session"))
                                                 .toObject()
                                                 .value(QStringLiteral("sample_count"))
                                                 .toDouble());
    const QString partial = path + QStringLiteral(".partial");
    QFile::remove(partial);
    const Writer w(path);
    std::vector<DamagedSampleBlock> damaged;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as our messages
    {
        Handle file(
            H5Fcreate(partial.toLocal8Bit().constData(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
            H5Fclose);
        if (!file.valid()) w.fail(QStringLiteral("the file cannot be created"));
        // Owner-only before any patient data goes in.
        QFile::setPermissions(partial, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        try {
            w.jsonAttributes(file, summary);
            {
                Handle samples(
                    w.checked(H5Gcreate2(file, "samples", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              "samples group"),
                    H5Gclose);
                ChannelDatasets sets(w, samples);
                hsize_t reported = 0;
                forEachStoredSample(
                    db, sessionId, {},
                    [&](const RecordedSample& s) {
                        sets.add(s);
                        if (progress && sets.written() != reported) {  // a chunk went out
                            reported = sets.written();
                            progress(static_cast<qint64>(reported), total);
                        }
                    },
                    &damaged);
                sets.flush();
                if (progress) progress(static_cast<qint64>(sets.written()), total);
            }
            writeEvents(w, file, loadEvents(db, sessionId));
        } catch (...) {
            QFile::remove(partial);
            throw;
        }
        if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) {
            QFile::remove(partial);
            w.fail(QStringLiteral("flush"));
        }
    }
    QFile::remove(path);
    if (!QFile::rename(partial, path)) {
        QFile::remove(partial);
        throw RecordsError(QStringLiteral("%1: cannot be written (rename)").arg(path));
    }
    return damaged;
}

}  // namespace softcpm
