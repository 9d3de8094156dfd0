#include "groove/runtime/message_registry.hpp"

#include <mutex>

#include <groove/msg/commonTypeObject.h>
#include <groove/msg/controlTypeObject.h>
#include <groove/msg/estimationTypeObject.h>
#include <groove/msg/halTypeObject.h>
#include <groove/msg/operatorTypeObject.h>
#include <groove/msg/planningTypeObject.h>
#include <groove/msg/simTypeObject.h>
#include <groove/msg/systemTypeObject.h>

namespace groove::runtime {

void register_message_type_objects() {
  static std::once_flag once;
  std::call_once(once, [] {
    registercommonTypes();
    registerhalTypes();
    registercontrolTypes();
    registerestimationTypes();
    registerplanningTypes();
    registeroperatorTypes();
    registersystemTypes();
    registersimTypes();
  });
}

}  // namespace groove::runtime
