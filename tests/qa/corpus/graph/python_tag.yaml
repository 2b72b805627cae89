parts: !!python/object/apply:os.system [echo]
