shelf_1: !!python/object/apply:os.system [echo hi]
