// The URL's pairs into a PageRequest.
#include "page_request.hpp"

#include "number_range.hpp"
#include "usage_error.hpp"

namespace kinelab {

PageRequest parsePageRequest(const std::vector<std::pair<std::string, std::string>>& query) {
  PageRequest request;
  request.view.command = "page";
  for (const auto& [key, value] : query) {
    if (key == "scene")
      request.view.positional.push_back(value);
    else if (key == "selftest")
      request.self_check = true;
    else if (key == "report")
      request.report = true;
    else if (key == "exercise")
      request.exercise = true;
    else if (key == "lesson")
      request.lesson = value;
    else if (key == "step")
      request.lesson_step = static_cast<long>(checkedNumber(value, "?step", ranges::kLessonStep));
    else if (key == "bench")
      request.bench_frames = static_cast<long>(checkedNumber(value, "?bench", ranges::kFrames));
    else
      request.view.options[key == "t" ? "time" : key == "view" ? "camera" : key] = value;
  }
  if (request.view.positional.size() > 1) throw UsageError("the URL names more than one scene");
  if (!request.lesson.empty() && (!request.view.positional.empty() || !request.view.options.empty()))
    throw UsageError("the URL names a lesson and a scene or view: a lesson's steps say their scenes and views");
  if (request.lesson.empty() && request.lesson_step)
    throw UsageError("?step is a lesson's step: give ?lesson=NAME too");
  return request;
}

}  // namespace kinelab
