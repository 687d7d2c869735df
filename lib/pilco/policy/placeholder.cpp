// Placeholder so the module library exists before its first source.
