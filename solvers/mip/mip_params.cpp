#include "solvers/mip/mip_params.h"

namespace uavcover {

nlohmann::json MipParams::to_json() const { return param::to_json(*this); }

void MipParams::validate() const { param::validate_fields(*this); }

}  // namespace uavcover
