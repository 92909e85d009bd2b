// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/subdivider.h>

#include <QObject>

namespace callipack::subdivide {

/// The `subdivide-levelset` plugin: Xu & Kaplan §3.2.
class LevelSetSubdivider : public QObject, public stages::Subdivider
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_SUBDIVIDER_IID FILE "subdivide_levelset.json")
    Q_INTERFACES(callipack::stages::Subdivider)
public:
    stages::PlacementResult placeLetters(const stages::PlacementInput &input,
                                      const QVariantMap &parameters,
                                      stages::Progress &progress) const override;
    stages::SubdivisionResult subdivide(const stages::SubdivisionInput &input,
                                        const QVariantMap &parameters,
                                        stages::Progress &progress) const override;
};

} // namespace callipack::subdivide
