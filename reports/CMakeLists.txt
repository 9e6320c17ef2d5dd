# The HTML/Markdown report of a results folder. It reads the folder only, through the results
# schema: nothing of the engine, the reference models or the signal module.
grainwave_module(NAME reports LIBS grainwave::results nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(grainwave_reports PRIVATE GRAINWAVE_GNUPLOT="${GNUPLOT_EXECUTABLE}")
