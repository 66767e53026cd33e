// placeholder: written by the spec/store test helper
