grainwave_module(NAME reports LIBS grainwave::verification nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(grainwave_reports PRIVATE GRAINWAVE_GNUPLOT="${GNUPLOT_EXECUTABLE}")
