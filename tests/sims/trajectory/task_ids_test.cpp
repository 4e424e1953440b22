// Versioned task ids (issue 17): this build's and older versions of a task are its ids;
// a newer version, another task's or a malformed one is not.
#include "trajectory/task_ids.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace testbed {
namespace {

TEST(TaskIds, OnlyThisAndOlderVersionsOfTheTask) {
  EXPECT_EQ(task_id("keepaway"), "keepaway-v2");
  EXPECT_EQ(task_id("acrobot"), "acrobot-height-v1");
  EXPECT_EQ(task_id("chess"), "");
  EXPECT_TRUE(is_task_id_of("keepaway-v2", "keepaway"));
  EXPECT_TRUE(is_task_id_of("keepaway-v1", "keepaway"));
  EXPECT_TRUE(is_task_id_of("acrobot-height-v1", "acrobot"));
  for (const char* id : {"keepaway-v3", "keepaway-v0", "keepaway-v02", "keepaway-v", "keepaway",
                         "keepaway-v1x", "acrobot-height-v1", "keepaway-v99999999999"})
    EXPECT_FALSE(is_task_id_of(id, "keepaway")) << id;
  EXPECT_FALSE(is_task_id_of("acrobot-height-v2", "acrobot"));
  EXPECT_FALSE(is_task_id_of("keepaway-v1", "chess"));
}

TEST(TaskIds, AFilesIdIsReadWhenThereAndChecked) {
  EXPECT_EQ(read_task_id(Json{{"task", "keepaway"}}, "keepaway", "f.json"), "");
  EXPECT_EQ(read_task_id(Json{{"task_id", "keepaway-v1"}}, "keepaway", "f.json"), "keepaway-v1");
  for (const Json& bad : {Json{{"task_id", "keepaway-v3"}}, Json{{"task_id", 2}},
                          Json{{"task_id", "acrobot-height-v1"}}}) {
    try {
      read_task_id(bad, "keepaway", "f.json");
      ADD_FAILURE() << bad.dump();
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find("f.json: key 'task_id' must be a version of keepaway"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace testbed
