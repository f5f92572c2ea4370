; not a starter
