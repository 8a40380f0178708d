"""How a plan becomes motion: pure pursuit, the speed controller and the kinematic bicycle (pure)."""
