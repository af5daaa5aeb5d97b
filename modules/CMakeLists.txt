# engine modules
