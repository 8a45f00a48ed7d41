name: folder_brain
brain: /
duration_s: 1
