// An override of controller.type to a controller without the AFC loop ("pd",
// "passive") takes the online mass estimator's keys with it: the document's
// controller.mass_estimator, estimator_* and nn_* keys are dropped, with a note,
// as an override of road.type drops the other types' road keys. Without this the
// automatic passive car of a compare study whose design runs an estimator would
// be refused (FindKeyConflict refuses those keys on pd and passive controllers).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace afcis {

// The estimator keys of the [controller] table `controller` when `type_name` is
// not "pd_afc", erased; the notes say which (`label` names the override).
std::vector<std::string> DropEstimatorKeys(toml::table& controller, std::string_view type_name,
                                           const std::string& label);

}  // namespace afcis
