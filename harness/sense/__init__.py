"""What a policy sees: the static map, the route tracker and the bird's-eye-view rasterizer (pure: numpy, cv2)."""
