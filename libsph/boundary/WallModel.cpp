#include "boundary/WallModel.hpp"

#include "core/Registry.hpp"

namespace sph {

namespace {
Registry<std::unique_ptr<WallModel>, const WallModelContext&> wallModels() {
    Registry<std::unique_ptr<WallModel>, const WallModelContext&> r("wallModel");
    r.add("adami", makeAdamiWall);
    return r;
}
} // namespace

std::unique_ptr<WallModel> makeWallModel(const std::string& name, const WallModelContext& context) {
    return wallModels().create(name, context);
}

std::vector<std::string> wallModelNames() {
    return wallModels().names();
}

} // namespace sph
