lesson: "A first step with nothing to show"
steps:
  - title: "The arm"
    caption: "Which arm?"
