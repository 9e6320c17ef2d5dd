# The contact laws: one line each. Adding a law is its file dem/laws/<name>_law.hpp (the law type
# with its Params and parameter table, History and compute(): dem/contact/contact_law.hpp) and one
# line here: the type, its header, and where it acts (PAIRS: between particles; WALLS: between a
# particle and a plate). The build generates from this table the law variants, the contact pass
# of every pair law with every wall law, and so the case-file parser, `grainwave params` and the
# allowed-name messages (README "Adding a contact law").
grainwave_law(LinearLaw linear_law.hpp PAIRS WALLS)
grainwave_law(HertzMindlinLaw hertz_mindlin_law.hpp PAIRS WALLS)
grainwave_law(LiFjaerLaw li_fjaer_law.hpp PAIRS)
