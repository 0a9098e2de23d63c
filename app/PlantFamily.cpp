#include "app/PlantFamily.h"

#include <QSet>

#include "app/JsonReader.h"
#include "app/Scenario.h"

namespace softcpm {

PlantFamily loadPlantFamily(const QString& path) {
    JsonObjectReader top(readJsonObjectFile(path), path, QString());
    PlantFamily family;
    family.description = top.text(QStringLiteral("description"), 2000, QString()).toStdString();
    const QJsonArray plants = top.array(QStringLiteral("plants"), true);
    top.finish();
    if (plants.isEmpty() || plants.size() > kMaxFamilyPlants) {
        top.fail(QStringLiteral("plants"), QStringLiteral("must hold 1 to %1 plants (got %2)")
                                               .arg(kMaxFamilyPlants)
                                               .arg(plants.size()));
    }
    QSet<QString> names;
    for (int i = 0; i < plants.size(); ++i) {
        const QString key = QStringLiteral("plants[%1]").arg(i);
        if (!plants[i].isObject()) {
            top.fail(key,
                     QStringLiteral("must be an object {\"name\": ..., \"parameters\": {...}}"));
        }
        JsonObjectReader entry(plants[i].toObject(), path, key);
        FamilyPlant plant;
        const QString name = entry.text(QStringLiteral("name"), 64);
        if (names.contains(name)) {
            entry.fail(QStringLiteral("name"),
                       QStringLiteral("'%1' is used twice; plant names must be unique").arg(name));
        }
        names.insert(name);
        plant.name = name.toStdString();
        plant.description =
            entry.text(QStringLiteral("description"), 2000, QString()).toStdString();
        plant.parameters = referencePlantParameters();
        const QJsonObject parameters = entry.object(QStringLiteral("parameters"), true);
        readPlantOverrides(entry, parameters, QStringLiteral("parameters"), plant.parameters);
        entry.finish();
        family.plants.push_back(std::move(plant));
    }
    return family;
}

}  // namespace softcpm
