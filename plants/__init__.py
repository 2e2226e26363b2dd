"""Physics of the soft robots: closed-form models and Drake plant builders."""
