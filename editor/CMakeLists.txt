# The scenario editor (sfgm_editor) lands here later; nothing is built yet.
