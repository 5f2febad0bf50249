from sb3_gradfree.cli import main

main()
