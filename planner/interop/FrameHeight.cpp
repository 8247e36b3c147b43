#include "interop/FrameHeight.h"

#include "interop/MissionItem.h"

namespace fp {

std::optional<double> localHeightInFrameM(const Workspace& ws, int frame, const Eigen::Vector2d& enM, double altM, double homeGroundM) {
    switch (frame) {
    case mav::GlobalAbsolute:
    case mav::GlobalInt: return altM - ws.datumAmslM;
    case mav::GlobalTerrainAlt:
    case mav::GlobalTerrainAltInt: return ws.terrain->heightM(enM.x(), enM.y()) + altM;
    case mav::GlobalRelativeAlt:
    case mav::GlobalRelativeAltInt: return homeGroundM + altM;
    default: return std::nullopt;
    }
}

} // namespace fp
