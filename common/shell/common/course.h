// The course's steps, in order: what `n` / `p` walk through and what each overlay's title says.
// A step's program is demos/<program>.cpp, built as bin/<program> and bin/<program>-offscreen.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rad {

struct CourseStep {
    int number = 0;
    std::string program; // e.g. "01_form_factor"
    std::string titleFr, titleEn;
};

const std::vector<CourseStep>& courseSteps();

// nullptr when the course has no such step.
const CourseStep* findCourseStep(int number);
const CourseStep* findCourseStep(const std::string& program);

// The step that n (delta = +1) or p (delta = -1) goes to from `here` (nullptr: from the first
// step): the nearest in that direction whose program `available` finds (built, registered);
// nullptr when there is none before the course's end.
const CourseStep* nextCourseStep(const CourseStep* here, int delta,
                                 const std::function<bool(const std::string&)>& available);

} // namespace rad
