#include "shell/common/course.h"

namespace rad {

const std::vector<CourseStep>& courseSteps() {
    static const std::vector<CourseStep> steps{
        {1, "01_form_factor", "Le facteur de forme entre deux surfaces",
         "The form factor between two surfaces"},
        {2, "02_hemisphere", "Projection sur l’hémisphère (Nusselt)",
         "Projection on the hemisphere (Nusselt)"},
        {3, "03_hemicube_cells", "L’hémicube et ses cellules", "The hemicube and its cells"},
        {4, "04_hemicube_projection", "Un patch projeté sur l’hémicube",
         "A patch projected on the hemicube"},
        {5, "05_occlusion", "L’occultation : le Z-buffer", "Occlusion: the Z-buffer"},
        {6, "06_hemicube_row", "Un hémicube donne une ligne de F", "One hemicube gives a row of F"},
        {7, "07_full_solve", "Le système linéaire, Gauss-Seidel",
         "The linear system, Gauss-Seidel"},
        {8, "08_display", "Affichage : plat, Gouraud, réflexions colorées",
         "Display: flat, Gouraud, colour bleeding"},
        {9, "09_progressive", "La radiosité progressive", "Progressive radiosity"},
        {10, "10_subdivision", "La discrétisation adaptative", "Adaptive discretisation"},
        {11, "11_scenes", "Exemples : grandes scènes", "Examples: large scenes"},
        {12, "12_hierarchical", "La radiosité hiérarchique", "Hierarchical radiosity"},
        {13, "13_two_pass", "Deux passes : radiosité, puis lancer de rayons",
         "Two passes: radiosity, then ray tracing"},
    };
    return steps;
}

const CourseStep* findCourseStep(int number) {
    for (const CourseStep& s : courseSteps())
        if (s.number == number) return &s;
    return nullptr;
}

const CourseStep* findCourseStep(const std::string& program) {
    for (const CourseStep& s : courseSteps())
        if (s.program == program) return &s;
    return nullptr;
}

const CourseStep* nextCourseStep(const CourseStep* here, int delta,
                                 const std::function<bool(const std::string&)>& available) {
    const auto& steps = courseSteps();
    int at = 0;
    for (size_t i = 0; i < steps.size(); ++i)
        if (here && steps[i].number == here->number) at = int(i);
    for (int i = at + delta; i >= 0 && i < int(steps.size()); i += delta)
        if (available(steps[size_t(i)].program)) return &steps[size_t(i)];
    return nullptr;
}

} // namespace rad
